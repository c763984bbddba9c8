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
  /// An episode still running after this many seconds of wall time is killed and recorded as
  /// unfinished; 0: no limit.
  double episode_time_limit_s = 1800;
};

/// Runs every episode of the configuration's shard that `dir` does not hold yet, showing the
/// progress on stderr. An episode that crashes, leaves no readable result or runs past the
/// time limit is recorded as a failed, unfinished episode (unfinishedEpisode; its log is named),
/// never left out of the rates. Returns 0 when every episode finished, 1 when some did not or a
/// worker could not be started, 2 when an episode found the input invalid (a bad setting, pool
/// or tree: the log says why; no further episode starts).
int runEpisodes(const EvalConfig& config, const RunOptions& options);

}  // namespace servotree::eval
