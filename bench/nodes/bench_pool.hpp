// The demonstration pool of the task-layer benchmarks: every block of scenes 0-9 (30 demos), the
// pool `servotree run --sim` records by default. A pool given with --pool=DIR or
// SERVOTREE_BENCH_POOL is used as it is; otherwise the benchmarks keep their own in the build
// folder and record it there with `servotree record` the first time (resumable: an interrupted
// recording continues where it stopped).
#pragma once

#include <filesystem>
#include <optional>

#include "servotree/servo/demo_set.hpp"
#include "servotree/sim/scene.hpp"

namespace servotree::bench {

class BenchPool {
 public:
  /// `given`: the user's pool, if any. Nothing is read or recorded until dir() is first called.
  explicit BenchPool(std::optional<std::filesystem::path> given);

  /// The pool's folder; the benchmarks' own pool is recorded first if it is incomplete. Throws
  /// std::runtime_error when the given pool does not load or the recording fails.
  const std::filesystem::path& dir();
  /// A freshly loaded set (its keyframe cache cold, as in a new `run --sim` episode).
  servo::DemoSet load();
  /// The shape-sorting scene the pool was recorded in and the benchmarks run.
  const sim::SceneSpec& scene() const { return scene_; }

 private:
  bool holdsEveryDemo(const std::filesystem::path& dir) const;
  void record(const std::filesystem::path& dir) const;

  std::optional<std::filesystem::path> given_;
  std::filesystem::path dir_;
  sim::SceneSpec scene_;
  bool ready_ = false;
};

}  // namespace servotree::bench
