#include "servotree/eval/config_options.hpp"

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "servotree/eval/tree_hash.hpp"
#include "servotree/util/seed_list.hpp"
#include "text.hpp"

namespace servotree::eval {

namespace fs = std::filesystem;

bool readOptions(const EvalOptions& options, EvalConfig& config, int& jobs, std::string& error) {
  auto fail = [&](const std::string& message) {
    error = message;
    return false;
  };
  if (options.tree.empty() || config.scene.empty() || options.seeds.empty() || options.demos.empty() ||
      options.out.empty())
    return fail("--tree, --scene, --seeds, --demos and --out are all needed (servotree eval --help)");
  if (!fs::is_regular_file(options.tree)) return fail("--tree " + options.tree + ": no such file");
  config.tree = fs::absolute(options.tree).lexically_normal().string();
  config.tree_hash = hashTreeFiles(config.tree);
  if (!parseSeeds(options.seeds, config.seeds, error)) return false;
  if (!fs::is_directory(options.demos))
    return fail("--demos " + options.demos + ": no such folder (record a pool with servotree record --seeds 0-9 "
                "--objects all --out " + options.demos + ")");
  config.demos = fs::absolute(options.demos).lexically_normal().string();
  char* end = nullptr;  // a whole decimal number, as every other numeric option of servotree is read
  const long n = options.jobs.empty() ? 0 : std::strtol(options.jobs.c_str(), &end, 10);
  if (!end || *end != '\0' || n < 1 || n > 64) return fail("-j '" + options.jobs + "': a number of workers from 1 to 64");
  jobs = int(n);
  return parseShard(options.shard, config.shard, error);
}

bool parseSeeds(const std::string& text, std::vector<std::uint64_t>& seeds, std::string& error) {
  if (util::parseSeedList(text, seeds, error)) return true;
  error = "--seeds '" + text + "': " + error;
  return false;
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

bool parseVariants(const std::vector<std::string>& texts, std::vector<Variant>& variants, std::string& error) {
  variants.clear();
  std::set<std::string> names;
  for (const std::string& text : texts) {
    Variant v;
    if (!parseVariant(text, v, error)) return false;
    if (!names.insert(v.name).second) {
      error = "--variant " + v.name + ": given twice";
      return false;
    }
    variants.push_back(v);
  }
  if (variants.empty()) variants.push_back({"default", {}});
  return true;
}

bool parseShard(const std::string& text, Shard& shard, std::string& error) {
  const auto slash = text.find('/');
  std::uint64_t i = 0, n = 0;
  if (slash == std::string::npos || !util::parseSeed(text.substr(0, slash), i) ||
      !util::parseSeed(text.substr(slash + 1), n) || n < 1 || n > 100000 || i < 1 || i > n) {
    error = "--shard '" + text + "': expected I/N with 1 <= I <= N (e.g. 1/4)";
    return false;
  }
  shard = {int(i), int(n)};
  return true;
}

std::string unknownSetting(const EvalConfig& config, const std::set<std::string>& keys) {
  const std::string tree_name = fs::path(config.tree).filename().string();
  auto check = [&](const std::string& setting, const std::string& where) -> std::string {
    const std::string key = settingKey(setting);
    if (key.empty()) return where + " '" + setting + "': expected key=value";
    if (!keys.count(key))
      return where + " '" + setting + "': no port of " + tree_name + " reads the key '" + key +
             "' (keys the tree reads: " + joined({keys.begin(), keys.end()}) + ")";
    return "";
  };
  for (const std::string& s : config.sets)
    if (std::string e = check(s, "--set"); !e.empty()) return e;
  for (const Variant& v : config.variants)
    for (const std::string& s : v.sets)
      if (std::string e = check(s, "--variant " + v.name); !e.empty()) return e;
  return "";
}

}  // namespace servotree::eval
