#include "servotree/sim_servo/pool_index.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "servotree/servo/demo.hpp"
#include "servotree/sim/take_off.hpp"
#include "servotree/util/atomic_write.hpp"

namespace servotree::sim_servo {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr const char* kIndexFormat = "servotree-demo-pool";
constexpr int kIndexFormatVersion = 1;

const char* statusName(JobStatus s) {
  switch (s) {
    case JobStatus::kOk: return "ok";
    case JobStatus::kExpertFailed: return "expert_failed";
    case JobStatus::kError: return "error";
    case JobStatus::kPending: break;
  }
  return "pending";
}

JobStatus statusFromName(const std::string& s) {
  if (s == "ok") return JobStatus::kOk;
  if (s == "expert_failed") return JobStatus::kExpertFailed;
  if (s == "error") return JobStatus::kError;
  return JobStatus::kPending;
}

Json optionalSeconds(const std::optional<double>& v) {
  return v ? Json(std::round(*v * 1000.0) / 1000.0) : Json(nullptr);
}

std::optional<double> secondsFrom(const Json& d, const char* key) {
  if (d.contains(key) && d[key].is_number()) return d[key].get<double>();
  return std::nullopt;
}

// The result's fields of an index entry, in the index's order.
Json resultJson(const JobResult& r) {
  Json d;
  d["status"] = statusName(r.status);
  d["kept"] = r.kept;
  d["frames"] = r.frames;
  d["reason"] = r.reason;
  d["wall_s"] = optionalSeconds(r.wall_s);
  d["sim_time_s"] = optionalSeconds(r.sim_time_s);
  d["format_version"] = r.format_version > 0 ? Json(r.format_version) : Json(nullptr);
  return d;
}

JobResult resultFromJson(const Json& d) {
  JobResult r;
  r.status = statusFromName(d.value("status", std::string()));
  r.kept = d.value("kept", false);
  r.frames = d.value("frames", std::size_t{0});
  r.reason = d.value("reason", std::string());
  r.wall_s = secondsFrom(d, "wall_s");
  r.sim_time_s = secondsFrom(d, "sim_time_s");
  if (d.contains("format_version") && d["format_version"].is_number_integer())
    r.format_version = d["format_version"].get<int>();
  return r;
}

// Seed-major, then in the scene's block order.
void sortEntries(std::vector<IndexEntry>& entries, const sim::SceneSpec& scene) {
  auto blockOrder = [&scene](const std::string& object) {
    for (std::size_t i = 0; i < scene.blocks.size(); ++i)
      if (scene.blocks[i].name == object) return i;
    return scene.blocks.size();
  };
  std::stable_sort(entries.begin(), entries.end(), [&](const IndexEntry& a, const IndexEntry& b) {
    if (a.job.seed != b.job.seed) return a.job.seed < b.job.seed;
    const std::size_t oa = blockOrder(a.job.object), ob = blockOrder(b.job.object);
    if (oa != ob) return oa < ob;
    return a.job.name < b.job.name;
  });
}

}  // namespace

std::string resultLine(const JobResult& result) { return resultJson(result).dump() + "\n"; }

bool parseResultLine(const std::string& line, JobResult& result) {
  try {
    const Json d = Json::parse(line);
    if (!d.is_object() || !d.contains("status")) return false;
    result = resultFromJson(d);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

fs::path indexPath(const fs::path& pool) { return pool / "index.json"; }

void writeIndex(const fs::path& pool, const PoolSettings& settings, const sim::SceneSpec& scene,
                std::vector<IndexEntry> entries) {
  sortEntries(entries, scene);
  // An entry carried over from an index written by hand may name a block the scene lacks.
  auto takenOffFirst = [&scene](const PoolJob& job) {
    try {
      return sim::blocksAbove(scene, job.seed, job.object);
    } catch (const sim::SceneError&) {
      return std::vector<std::string>{};
    }
  };
  std::size_t present = 0, failed = 0, errors = 0, pending = 0;
  Json demos = Json::array();
  for (const IndexEntry& e : entries) {
    present += e.result.status == JobStatus::kOk;
    failed += e.result.status == JobStatus::kExpertFailed;
    errors += e.result.status == JobStatus::kError;
    pending += e.result.status == JobStatus::kPending;
    Json d;
    d["name"] = e.job.name;
    d["object"] = e.job.object;
    d["seed"] = e.job.seed;
    d["taken_off_first"] = takenOffFirst(e.job);
    d.update(resultJson(e.result));
    demos.push_back(std::move(d));
  }
  Json index;
  index["format"] = kIndexFormat;
  index["format_version"] = kIndexFormatVersion;
  index["scene"] = settings.scene;
  index["resolution"] = {{"width", settings.width_px}, {"height", settings.height_px}};
  index["depth_noise"] = settings.depth_noise ? "d435" : "off";
  index["demo_format_version"] = servo::kDemoFormatVersion;
  index["summary"] = {{"demos", entries.size()},
                      {"present", present},
                      {"expert_failed", failed},
                      {"errors", errors},
                      {"pending", pending}};
  index["demos"] = std::move(demos);
  util::writeFileAtomically(indexPath(pool), index.dump(2) + "\n");
}

std::optional<PoolIndex> readIndex(const fs::path& pool) {
  const fs::path file = indexPath(pool);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  try {
    const Json j = Json::parse(in);
    if (!j.is_object() || j.value("format", std::string()) != kIndexFormat)
      throw std::runtime_error("not a servotree pool index (\"format\" is not \"" + std::string(kIndexFormat) + "\")");
    PoolIndex index;
    index.settings.scene = j.at("scene").get<std::string>();
    index.settings.width_px = j.at("resolution").at("width").get<int>();
    index.settings.height_px = j.at("resolution").at("height").get<int>();
    index.settings.depth_noise = j.value("depth_noise", std::string("off")) == "d435";  // older pools: exact depth
    for (const Json& d : j.at("demos")) {
      IndexEntry e;
      e.job.name = d.at("name").get<std::string>();
      e.job.object = d.at("object").get<std::string>();
      e.job.seed = d.at("seed").get<std::uint64_t>();
      e.result = resultFromJson(d);
      index.entries.push_back(std::move(e));
    }
    return index;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

}  // namespace servotree::sim_servo
