#include "servotree/eval/config.hpp"

#include <stdexcept>

namespace servotree::eval {

std::vector<std::pair<std::uint64_t, int>> EvalConfig::allEpisodes() const {
  std::vector<std::pair<std::uint64_t, int>> episodes;
  for (std::uint64_t seed : seeds)
    for (int v = 0; v < int(variants.size()); ++v) episodes.emplace_back(seed, v);
  return episodes;
}

std::vector<std::pair<std::uint64_t, int>> EvalConfig::shardEpisodes() const {
  const auto all = allEpisodes();
  std::vector<std::pair<std::uint64_t, int>> mine;
  for (std::size_t k = std::size_t(shard.index - 1); k < all.size(); k += std::size_t(shard.count)) mine.push_back(all[k]);
  return mine;
}

nlohmann::json EvalConfig::toJson() const {
  nlohmann::json variants_json = nlohmann::json::array();
  for (const Variant& v : variants) variants_json.push_back({{"name", v.name}, {"sets", v.sets}});
  return {{"format", "servotree-eval 1"}, {"tree", tree},       {"tree_id", tree_id},   {"tree_hash", tree_hash},
          {"scene", scene},               {"seeds", seeds},     {"demos", demos},       {"sets", sets},
          {"variants", variants_json},    {"fault", fault},     {"flow", flow}, {"features", features},
          {"depth_noise", depth_noise},   {"vary", vary},       {"colour_balance", colour_balance},
          {"shard", {{"index", shard.index}, {"count", shard.count}}}};
}

EvalConfig EvalConfig::fromJson(const nlohmann::json& j) {
  try {
    if (j.at("format") != "servotree-eval 1") throw std::invalid_argument("format is not 'servotree-eval 1'");
    EvalConfig c;
    c.tree = j.at("tree");
    c.tree_id = j.at("tree_id");
    c.tree_hash = j.at("tree_hash");
    c.scene = j.at("scene");
    c.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    c.demos = j.at("demos");
    c.sets = j.at("sets").get<std::vector<std::string>>();
    for (const nlohmann::json& v : j.at("variants")) c.variants.push_back({v.at("name"), v.at("sets")});
    c.fault = j.at("fault");
    c.flow = j.at("flow");
    c.features = j.value("features", false);
    // Configurations written before these options existed ran nominal scenes with exact depth.
    c.depth_noise = j.value("depth_noise", "off");
    c.colour_balance = j.value("colour_balance", "off");
    c.vary = j.value("vary", std::vector<std::string>{});
    c.shard = {j.at("shard").at("index"), j.at("shard").at("count")};
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not an evaluation configuration: ") + e.what());
  }
}

std::vector<std::string> differences(const EvalConfig& a, const EvalConfig& b, bool with_shard) {
  nlohmann::json ja = a.toJson(), jb = b.toJson();
  std::vector<std::string> fields;
  for (auto it = ja.begin(); it != ja.end(); ++it) {
    if (it.key() == "shard" && !with_shard) continue;
    if (jb[it.key()] != it.value()) fields.push_back(it.key() == "tree_hash" ? "tree_hash (the tree file changed)" : it.key());
  }
  return fields;
}

}  // namespace servotree::eval
