#include "servotree/eval/episode_record.hpp"

#include <fstream>

#include "servotree/util/atomic_write.hpp"

namespace servotree::eval {

namespace fs = std::filesystem;

fs::path episodeFile(const fs::path& dir, const std::string& variant, std::uint64_t seed) {
  return dir / "episodes" / variant / (std::to_string(seed) + ".json");
}

nlohmann::json readEpisode(const fs::path& dir, const std::string& variant, std::uint64_t seed) {
  std::ifstream in(episodeFile(dir, variant, seed));
  if (!in) return nullptr;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("variant", "") != variant || j.value("seed", std::uint64_t(0)) != seed ||
      !j.contains("result") || !j["result"].contains("steps") || !j["result"]["steps"].is_array())
    return nullptr;
  return j;
}

void writeEpisode(const fs::path& dir, const std::string& variant, std::uint64_t seed, const nlohmann::json& record) {
  util::writeFileAtomically(episodeFile(dir, variant, seed), record.dump(1) + "\n");
}

nlohmann::json unfinishedEpisode(std::uint64_t seed, const std::string& variant, const std::string& why,
                                 int exit_status, double wall_s) {
  return {{"seed", seed},
          {"variant", variant},
          {"exit_status", exit_status},
          {"wall_s", wall_s},
          {"result", {{"unfinished", why}, {"steps", nlohmann::json::array()}, {"inserted", 0},
                      {"blocks", nlohmann::json::array()}, {"tree_status", "UNFINISHED"}}}};
}

bool isUnfinished(const nlohmann::json& record) {
  return record.contains("result") && record["result"].contains("unfinished");
}

std::vector<nlohmann::json> finishedEpisodes(const fs::path& dir, const EvalConfig& config, std::size_t& missing) {
  std::vector<nlohmann::json> episodes;
  missing = 0;
  for (const auto& [seed, variant] : config.shardEpisodes()) {
    nlohmann::json e = readEpisode(dir, config.variants[std::size_t(variant)].name, seed);
    if (e.is_null()) ++missing;
    else episodes.push_back(std::move(e));
  }
  return episodes;
}

}  // namespace servotree::eval
