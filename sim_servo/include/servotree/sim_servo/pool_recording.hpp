// Recording a demonstration pool: the resume check (what is kept, redone or in the way), one
// forked worker process per demo, N at a time (util::runInChildProcesses; each opens its own
// renderer, as an EGL context does not survive fork()), and the index after every finished
// demo. Nothing here prints: the run reports through a PoolObserver and returns a PoolRecording.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "servotree/sim/scene.hpp"
#include "servotree/sim_servo/pool_index.hpp"
#include "servotree/sim_servo/pool_plan.hpp"

namespace servotree::sim_servo {

/// Runs the expert for one job (after taking off sim::blocksAbove(), then back to the home pose)
/// and, when it succeeded, saves the demo into pool/<name>. A failed take-off is kExpertFailed
/// saying which block. Never throws: an exception becomes JobStatus::kError with its message.
JobResult recordJob(const sim::SceneSpec& scene, const PoolJob& job, const PoolSettings& settings,
                    const std::filesystem::path& pool);

/// Why this machine cannot render `scene`, tried in a child process so that this one stays free
/// of GL (the pool forks its workers after it); empty when it can, or when that cannot be told.
std::string renderingProblem(const sim::SceneSpec& scene);

struct PoolRequest {
  std::filesystem::path dir;
  PoolSettings settings;
  std::vector<PoolJob> jobs;
  int workers = 1;       ///< worker processes at once
  bool dry_run = false;  ///< plan only: nothing is created, removed or recorded
};

/// What a run does with a job.
enum class JobPlan { kKeep, kRecord, kRecordAgain };

struct PoolRecording {
  std::filesystem::path dir;
  /// Not empty: the input is invalid and nothing was touched (the folder cannot be made, the pool
  /// is locked, its settings differ, folders are in the way); one line each.
  std::vector<std::string> invalid;
  /// Not empty: the run stopped before recording (a broken folder could not be removed).
  std::string error;
  bool dry_run = false;
  std::vector<PoolJob> jobs;
  std::vector<JobPlan> plan;                              ///< per job
  std::vector<std::vector<std::string>> taken_off_first;  ///< per job, sim::blocksAbove()
  std::vector<JobResult> results;                         ///< per job; kept demos from the start
  std::size_t kept = 0;       ///< jobs whose demo was complete already
  std::size_t to_record = 0;  ///< jobs recorded (again) by this run
  std::size_t finished = 0;   ///< of those, finished so far
  int workers = 0;            ///< worker processes at once; 0 when nothing is recorded
  double wall_s = 0;          ///< from the first worker to the last demo

  std::size_t count(JobStatus status) const;
  /// Every job's demo is in the pool.
  bool complete() const { return count(JobStatus::kOk) == jobs.size(); }
};

/// What a pool run tells while it runs; every call comes from the calling thread.
class PoolObserver {
 public:
  virtual ~PoolObserver() = default;
  /// A line for the user that does not stop the run: a broken folder recorded again, an
  /// unreadable index written again, an index that could not be written.
  virtual void note(const std::string& line) = 0;
  /// The plan stands, the kept demos are known and recording starts (not in a dry run).
  virtual void starting(const PoolRecording& pool) = 0;
  /// pool.results[job] is in (and in the index).
  virtual void demoFinished(const PoolRecording& pool, std::size_t job) = 0;
  /// About once a second while demos are being recorded and none finishes.
  virtual void tick(const PoolRecording& pool) = 0;
};

/// The whole pool: checks the folder, takes its lock (PoolLock), reads the old index and
/// refuses other settings, judges each job's folder (inspectDemoFolder), and unless it is a dry
/// run removes broken folders and stale temporaries, then records the rest in worker processes,
/// writing the index after every finished demo. Demos of earlier runs with other seeds or blocks
/// stay in the index. Throws only what the file system or the scene throws unexpectedly.
PoolRecording recordPool(const sim::SceneSpec& scene, const PoolRequest& request, PoolObserver& observer);

}  // namespace servotree::sim_servo
