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
          {"demos_from_evaluated_scenes", demos_from_evaluated_scenes},
          {"shard", {{"index", shard.index}, {"count", shard.count}}}};
}

namespace {

// `j[name]` as a T; a missing field or one of another type is named in the error.
template <class T>
T field(const nlohmann::json& j, const std::string& name) {
  if (!j.contains(name)) throw std::invalid_argument("no field '" + name + "'");
  try {
    return j.at(name).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("field '" + name + "': " + e.what());
  }
}

// An optional field: `fallback` when it is missing.
template <class T>
T field(const nlohmann::json& j, const std::string& name, T fallback) {
  return j.contains(name) ? field<T>(j, name) : fallback;
}

}  // namespace

EvalConfig EvalConfig::fromJson(const nlohmann::json& j) {
  try {
    if (!j.is_object()) throw std::invalid_argument("not a JSON object");
    if (field<std::string>(j, "format") != "servotree-eval 1") throw std::invalid_argument("format is not 'servotree-eval 1'");
    EvalConfig c;
    c.tree = field<std::string>(j, "tree");
    c.tree_id = field<std::string>(j, "tree_id");
    c.tree_hash = field<std::string>(j, "tree_hash");
    c.scene = field<std::string>(j, "scene");
    c.seeds = field<std::vector<std::uint64_t>>(j, "seeds");
    c.demos = field<std::string>(j, "demos");
    c.sets = field<std::vector<std::string>>(j, "sets");
    for (const nlohmann::json& v : field<nlohmann::json>(j, "variants"))
      c.variants.push_back({field<std::string>(v, "name"), field<std::vector<std::string>>(v, "sets")});
    c.fault = field<std::string>(j, "fault");
    c.flow = field<std::string>(j, "flow");
    c.features = field<bool>(j, "features", false);
    // Configurations written before these options existed ran nominal scenes with exact depth.
    c.depth_noise = field<std::string>(j, "depth_noise", "off");
    c.colour_balance = field<std::string>(j, "colour_balance", "off");
    c.vary = field<std::vector<std::string>>(j, "vary", {});
    c.demos_from_evaluated_scenes = field<std::vector<std::string>>(j, "demos_from_evaluated_scenes", {});
    const nlohmann::json shard = field<nlohmann::json>(j, "shard");
    c.shard = {field<int>(shard, "index"), field<int>(shard, "count")};
    return c;
  } catch (const std::exception& e) {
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
