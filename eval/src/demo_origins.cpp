#include "servotree/eval/demo_origins.hpp"

#include <set>

namespace servotree::eval {

std::vector<std::string> demosFromEvaluatedScenes(const std::vector<DemoOrigin>& pool,
                                                  const std::vector<std::uint64_t>& seeds) {
  const std::set<std::uint64_t> evaluated(seeds.begin(), seeds.end());
  std::vector<std::string> clashes;
  for (const DemoOrigin& demo : pool)
    if (evaluated.count(demo.scene_seed)) clashes.push_back(demo.name + " (seed " + std::to_string(demo.scene_seed) + ")");
  return clashes;
}

std::string evaluatedSceneRefusal(const std::vector<std::string>& clashes) {
  constexpr std::size_t kNamed = 5;
  std::string list;
  for (std::size_t i = 0; i < clashes.size() && i < kNamed; ++i) list += (i ? ", " : "") + clashes[i];
  if (clashes.size() > kNamed) list += " and " + std::to_string(clashes.size() - kNamed) + " more";
  return std::to_string(clashes.size()) + " demo(s) of the pool come from scenes this evaluation scores: " + list +
         ". A figure on those scenes would measure replaying what was demonstrated there. Evaluate other seeds, "
         "or pass --allow-demo-scenes to run it anyway (config.json and summary.json then list these demos)";
}

}  // namespace servotree::eval
