#include "servotree/eval/merge.hpp"

#include <optional>
#include <set>

#include "servotree/eval/episode_record.hpp"
#include "servotree/eval/results_folder.hpp"
#include "text.hpp"

namespace servotree::eval {

bool readShards(const std::vector<std::string>& dirs, Shards& shards, std::string& error) {
  shards = Shards();
  shards.dirs = dirs;
  for (const std::string& d : dirs) {
    const std::optional<EvalConfig> c = readConfig(d, error);
    if (!c) return false;
    shards.configs.push_back(*c);
  }
  const std::vector<EvalConfig>& configs = shards.configs;
  std::set<int> indices;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const std::vector<std::string> diff = differences(configs[0], configs[i], false);
    if (!diff.empty()) {
      error = dirs[i] + " is a shard of another evaluation than " + dirs[0] + " (they differ in: " + joined(diff) + ")";
      return false;
    }
    if (configs[i].shard.count != configs[0].shard.count) {
      error = dirs[i] + " is shard " + std::to_string(configs[i].shard.index) + "/" +
              std::to_string(configs[i].shard.count) + ", " + dirs[0] + " one of " +
              std::to_string(configs[0].shard.count);
      return false;
    }
    if (!indices.insert(configs[i].shard.index).second) {
      error = "shard " + std::to_string(configs[i].shard.index) + " is given twice (" + dirs[i] + ")";
      return false;
    }
  }
  for (std::size_t i = 0; i < configs.size(); ++i) {
    std::size_t missing = 0;
    (void)finishedEpisodes(dirs[i], configs[i], missing);
    if (missing) {
      error = dirs[i] + " has " + std::to_string(missing) + " unfinished episode(s); rerun its eval command first";
      return false;
    }
  }
  if (!configs.empty()) {
    shards.merged = configs[0];
    shards.merged.shard = {1, 1};
  }
  return true;
}

void copyEpisodes(const Shards& shards, const std::filesystem::path& dir) {
  for (std::size_t i = 0; i < shards.configs.size(); ++i)
    for (const auto& [seed, variant] : shards.configs[i].shardEpisodes()) {
      const std::string& name = shards.configs[i].variants[std::size_t(variant)].name;
      writeEpisode(dir, name, seed, readEpisode(shards.dirs[i], name, seed));
    }
}

}  // namespace servotree::eval
