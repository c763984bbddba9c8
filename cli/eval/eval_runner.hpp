// Runs an evaluation's episodes (docs/eval.md): each one a `servotree run ... --sim --result`
// child process, at most `jobs` at a time, each finished episode stored atomically under
// DIR/episodes so that a rerun goes on where an interrupted one stopped.
#pragma once

#include <filesystem>
#include <string>

#include "eval_config.hpp"

namespace servotree::cli::eval {

struct RunOptions {
  std::filesystem::path dir;
  std::filesystem::path servotree;  ///< the binary the workers run
  int jobs = 1;
};

/// Runs every episode of the configuration's shard that `dir` does not hold yet. Returns 0
/// when all are done, 1 when some episode crashed (its log is named; a rerun tries it again),
/// 2 when an episode found the input invalid (a bad setting, pool or tree: the log says why).
int runEpisodes(const EvalConfig& config, const RunOptions& options);

}  // namespace servotree::cli::eval
