#include "eval_config.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace servotree::cli::eval {
namespace {

namespace fs = std::filesystem;

bool parseNumber(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos) return false;
  value = std::stoull(text);
  return true;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// FNV-1a, 64 bit: only to tell one tree text from another, not for security.
void fnv(std::uint64_t& h, const std::string& text) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
}

void hashRecursively(const fs::path& file, std::uint64_t& h, std::set<fs::path>& seen) {
  const fs::path canonical = fs::weakly_canonical(file);
  if (!seen.insert(canonical).second) return;
  const std::string text = readFile(canonical);
  fnv(h, canonical.filename().string());
  fnv(h, text);
  static const std::regex include(R"re(<include\s+path\s*=\s*"([^"]+)")re");
  for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
    const fs::path included = canonical.parent_path() / (*it)[1].str();
    if (fs::exists(included)) hashRecursively(included, h, seen);
  }
}

}  // namespace

bool parseSeeds(const std::string& text, std::vector<std::uint64_t>& seeds, std::string& error) {
  seeds.clear();
  std::set<std::uint64_t> seen;
  std::stringstream in(text);
  std::string part;
  if (text.empty()) {
    error = "--seeds: empty; give a range such as 1000-1099";
    return false;
  }
  while (std::getline(in, part, ',')) {
    const auto dash = part.find('-');
    std::uint64_t a = 0, b = 0;
    const bool ok = dash == std::string::npos ? parseNumber(part, a) && (b = a, true)
                                              : parseNumber(part.substr(0, dash), a) && parseNumber(part.substr(dash + 1), b);
    if (!ok) {
      error = "--seeds '" + text + "': '" + part + "' is not a seed or a range A-B of whole numbers";
      return false;
    }
    if (b < a) {
      error = "--seeds '" + text + "': the range " + part + " ends before it starts";
      return false;
    }
    if (b - a >= 100000 || seeds.size() + (b - a) > 100000) {
      error = "--seeds '" + text + "': more than 100000 seeds";
      return false;
    }
    for (std::uint64_t s = a; s <= b; ++s)
      if (seen.insert(s).second) seeds.push_back(s);
  }
  return true;
}

std::string settingKey(const std::string& setting) {
  const auto eq = setting.find('=');
  return eq == std::string::npos ? "" : setting.substr(0, eq);
}

bool parseVariant(const std::string& text, Variant& variant, std::string& error) {
  const auto colon = text.find(':');
  variant = Variant();
  variant.name = text.substr(0, colon);
  static const std::regex name(R"([A-Za-z0-9_.+-]+)");
  if (!std::regex_match(variant.name, name)) {
    error = "--variant '" + text + "': the name before ':' must be letters, digits and _.+- only";
    return false;
  }
  if (colon == std::string::npos) return true;  // a variant with no values of its own
  std::stringstream in(text.substr(colon + 1));
  std::string setting;
  while (std::getline(in, setting, ',')) {
    if (settingKey(setting).empty()) {
      error = "--variant '" + text + "': '" + setting + "' is not key=value";
      return false;
    }
    variant.sets.push_back(setting);
  }
  return true;
}

bool parseShard(const std::string& text, Shard& shard, std::string& error) {
  const auto slash = text.find('/');
  std::uint64_t i = 0, n = 0;
  if (slash == std::string::npos || !parseNumber(text.substr(0, slash), i) || !parseNumber(text.substr(slash + 1), n) ||
      n < 1 || n > 100000 || i < 1 || i > n) {
    error = "--shard '" + text + "': expected I/N with 1 <= I <= N (e.g. 1/4)";
    return false;
  }
  shard = {int(i), int(n)};
  return true;
}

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

std::string hashTreeFiles(const std::string& tree_file) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::set<fs::path> seen;
  hashRecursively(tree_file, h, seen);
  std::ostringstream hex;
  hex << std::hex << h;
  return hex.str();
}

}  // namespace servotree::cli::eval
