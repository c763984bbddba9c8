// Runs an evaluation's episodes (docs/eval.md): each one a `servotree run ... --sim --result`
// child process (util::runInChildProcesses), at most `jobs` at a time, each finished episode
// stored atomically under DIR/episodes so that a rerun goes on where an interrupted one stopped.
#pragma once

#include <filesystem>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

struct RunOptions {
  std::filesystem::path dir;
  std::filesystem::path servotree;  ///< the binary the workers run
  int jobs = 1;
};

/// Runs every episode of the configuration's shard that `dir` does not hold yet, showing the
/// progress on stderr. Returns 0 when all are done, 1 when some episode crashed (its log is
/// named; a rerun tries it again) or a worker could not be started, 2 when an episode found the
/// input invalid (a bad setting, pool or tree: the log says why; no further episode starts).
int runEpisodes(const EvalConfig& config, const RunOptions& options);

}  // namespace servotree::eval
