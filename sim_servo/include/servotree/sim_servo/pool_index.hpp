// POOL/index.json: what a pool holds and how each demo of it fared (demo-format.md, "Pools"),
// rewritten after every finished demo, so that after a crash it says what was finished.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "servotree/sim/scene.hpp"
#include "servotree/sim_servo/pool_plan.hpp"

namespace servotree::sim_servo {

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

/// A job's result as one line of JSON, the fields the index gives it (times rounded to the
/// millisecond): how a worker process reports to the pool.
std::string resultLine(const JobResult& result);
/// The result resultLine() wrote; false when `line` is not one.
bool parseResultLine(const std::string& line, JobResult& result);

struct IndexEntry {
  PoolJob job;
  JobResult result;
};

struct PoolIndex {
  PoolSettings settings;
  std::vector<IndexEntry> entries;
};

/// POOL/index.json.
std::filesystem::path indexPath(const std::filesystem::path& pool);

/// Writes POOL/index.json (util::writeFileAtomically): the settings, a summary and the entries,
/// seed-major in scene block order, each with the blocks taken off before it (sim::blocksAbove).
/// Throws std::runtime_error when it cannot.
void writeIndex(const std::filesystem::path& pool, const PoolSettings& settings, const sim::SceneSpec& scene,
                std::vector<IndexEntry> entries);

/// Reads POOL/index.json; nothing when there is none. Throws std::runtime_error naming the file
/// when it cannot be read as an index.
std::optional<PoolIndex> readIndex(const std::filesystem::path& pool);

}  // namespace servotree::sim_servo
