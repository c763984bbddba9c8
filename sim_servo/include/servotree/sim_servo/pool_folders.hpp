// What is on disk in a demonstration pool before a run records into it: each job's folder (kept,
// redone or in the way), the hidden temporaries an interrupted save leaves behind, and the lock
// that lets one run at a time write the pool.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "servotree/sim_servo/pool_plan.hpp"

namespace servotree::sim_servo {

/// What is found at a job's folder before recording.
enum class FolderState {
  kAbsent,
  kComplete,  ///< loads (manifest and every frame's files) and is this job's demo: kept
  kBroken,    ///< a demo folder that does not load (corrupt, truncated): redone
  kConflict,  ///< something else is there (another demo, not a demo at all): never touched
};

struct FolderCheck {
  FolderState state = FolderState::kAbsent;
  std::string why;  ///< for kBroken and kConflict
  std::size_t frames = 0;
  int format_version = 0;
};

/// Judges `dir`, the folder of `job` in a pool recorded with `settings`. A present, non-empty
/// file counts for each frame's images (decoding them would cost as much as writing them).
FolderCheck inspectDemoFolder(const std::filesystem::path& dir, const PoolJob& job, const PoolSettings& settings);

/// Whether every job's folder in `pool` holds its complete demo.
bool poolIsComplete(const std::filesystem::path& pool, const std::vector<PoolJob>& jobs, const PoolSettings& settings);

/// Removes the hidden `.NAME.tmp-*` siblings an interrupted save of NAME leaves behind in `pool`.
/// Returns how many were removed.
int removeStaleTemporaries(const std::filesystem::path& pool, const std::string& name);

/// POOL/.record.lock, held (flock) for the whole run, by the worker processes too (they inherit
/// it): two runs writing one pool would record the same demos twice and race on the index.
class PoolLock {
 public:
  /// Takes the lock of the existing folder `pool`, without waiting; error() says why not.
  explicit PoolLock(const std::filesystem::path& pool);
  ~PoolLock();
  PoolLock(const PoolLock&) = delete;
  PoolLock& operator=(const PoolLock&) = delete;

  bool held() const { return error_.empty(); }
  /// Empty when held; otherwise "another `servotree record` is writing POOL ..." or why the lock
  /// file cannot be made.
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::string error_;
};

}  // namespace servotree::sim_servo
