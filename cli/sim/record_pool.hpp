// Demonstration pools for `servotree record --seeds ... --objects ...`: one expert demonstration
// per (scene seed, block) in POOL/<object>_<seed>/, an index (POOL/index.json), resuming an
// interrupted pool, and N worker processes. In a tower scene a job first takes the blocks above
// its block off (unrecorded), so each demo shows its block at the level where it lies once they
// are gone. The single-demo form stays in cmd_record.cpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "servotree/sim/recorder.hpp"
#include "servotree/sim/scene.hpp"

namespace servotree::cli::pool {

/// The seed list of `--seeds`: "A-B", "A,B,C" or a mix ("0-4,7,10-12"), in the given order,
/// repeats dropped. False with `error` saying what is wrong (without the option's name).
bool parseSeedList(const std::string& text, std::vector<std::uint64_t>& seeds, std::string& error);

/// The blocks of `--objects`: "all" (the scene's blocks, in scene order) or a comma list, repeats
/// dropped. False with `error` naming the unknown block and listing the scene's blocks.
bool parseObjectList(const std::string& text, const sim::SceneSpec& scene, std::vector<std::string>& objects,
                     std::string& error);

struct PoolJob {
  std::string name;  ///< folder name in the pool: <object>_<seed>
  std::string object;
  std::uint64_t seed = 0;
};

/// Seed-major (every block of the first seed, then the next seed), so that an interrupted pool
/// holds whole seeds.
std::vector<PoolJob> makeJobs(const std::vector<std::uint64_t>& seeds, const std::vector<std::string>& objects);

/// The blocks a job's expert takes off first, top first, each into its own hole and unrecorded:
/// in a tower scene the blocks stacked above `object` at `seed` (from the seeded placement);
/// none in a scattered scene. Throws sim::SceneError for an unknown block.
std::vector<std::string> blocksAbove(const sim::SceneSpec& scene, std::uint64_t seed, const std::string& object);

/// Makes a recording with `options` start by taking blocksAbove() off, unrecorded, and going back
/// to the home pose (options.before_recording); when that fails, the recording throws
/// TakeOffFailed, naming the block. Returns the blocks, none when there is nothing to take off.
std::vector<std::string> takeBlocksAboveOffFirst(sim::RecordOptions& options, const sim::SceneSpec& scene,
                                                 std::uint64_t seed, const std::string& object);

/// The expert failed on a block it was taking off before the recording.
struct TakeOffFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What a run of the pool records; the index refuses a run whose settings differ from the pool's.
struct PoolSettings {
  std::string scene;  ///< the scene's name (what the demos' `task` says)
  int width_px = 256;
  int height_px = 256;
  bool depth_noise = false;  ///< depth rendered with the D435-like noise model (--depth-noise d435)
};

enum class JobStatus { kPending, kOk, kExpertFailed, kError };

struct JobResult {
  JobStatus status = JobStatus::kPending;
  bool kept = false;   ///< the demo was already complete when this run started
  std::string reason;  ///< why the expert failed, or the error
  std::size_t frames = 0;
  std::optional<double> wall_s;      ///< recording and saving, in the worker
  std::optional<double> sim_time_s;  ///< simulated time of the episode
  int format_version = 0;            ///< of the demo on disk; 0 when there is none
};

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

FolderCheck inspectDemoFolder(const std::filesystem::path& dir, const PoolJob& job, const PoolSettings& settings);

/// Removes the hidden `.NAME.tmp-*` siblings an interrupted saveDemonstration leaves behind.
/// Returns how many were removed.
int removeStaleTemporaries(const std::filesystem::path& pool, const std::string& name);

/// Worker w's share of `count` jobs for `workers` workers: every workers-th job from w.
std::vector<std::size_t> workerShare(std::size_t count, int worker, int workers);

/// Runs the expert for one job (after taking off blocksAbove(), then back to the home pose) and,
/// when it succeeded, saves the demo into pool/<name>. A failed take-off is kExpertFailed saying
/// which block. Never throws: an exception becomes JobStatus::kError with its message.
JobResult recordJob(const sim::SceneSpec& scene, const PoolJob& job, const PoolSettings& settings,
                    const std::filesystem::path& pool);

struct IndexEntry {
  PoolJob job;
  JobResult result;
};

/// POOL/index.json, written to a hidden temporary file and renamed into place.
void writeIndex(const std::filesystem::path& pool, const PoolSettings& settings, const sim::SceneSpec& scene,
                std::vector<IndexEntry> entries);

struct PoolIndex {
  PoolSettings settings;
  std::vector<IndexEntry> entries;
};

/// Reads POOL/index.json; nothing when there is none. Throws std::runtime_error when it cannot
/// be read as an index.
std::optional<PoolIndex> readIndex(const std::filesystem::path& pool);

struct PoolRequest {
  std::filesystem::path dir;
  PoolSettings settings;
  std::vector<PoolJob> jobs;
  int workers = 1;
  bool dry_run = false;  ///< say what would be recorded, kept or redone, and stop
};

/// The whole pool: resume check, worker processes (forked here; each creates its own renderer),
/// per-demo lines on stdout, progress on stderr, the index after every finished demo. Returns the
/// exit status: 0 every demo present, 1 some expert episode failed (or a job hit an error), 2
/// invalid input (the pool is locked, its settings differ, a folder in the way).
int recordPool(const sim::SceneSpec& scene, const PoolRequest& request);

}  // namespace servotree::cli::pool
