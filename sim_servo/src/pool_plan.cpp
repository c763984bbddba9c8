#include "servotree/sim_servo/pool_plan.hpp"

#include <algorithm>

namespace servotree::sim_servo {

bool parseObjectList(const std::string& text, const sim::SceneSpec& scene, std::vector<std::string>& objects,
                     std::string& error) {
  objects.clear();
  if (text == "all") {
    objects = allBlocks(scene);
    return true;
  }
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) {
      error = "empty item (expected 'all' or names such as square,circle)";
      return false;
    }
    try {
      scene.blockIndex(item);
    } catch (const sim::SceneError& e) {
      error = e.what();
      return false;
    }
    if (std::find(objects.begin(), objects.end(), item) == objects.end()) objects.push_back(item);
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

std::vector<std::string> allBlocks(const sim::SceneSpec& scene) {
  std::vector<std::string> names;
  for (const sim::BlockSpec& b : scene.blocks) names.push_back(b.name);
  return names;
}

std::vector<PoolJob> makeJobs(const std::vector<std::uint64_t>& seeds, const std::vector<std::string>& objects) {
  std::vector<PoolJob> jobs;
  for (const std::uint64_t seed : seeds)
    for (const std::string& object : objects) jobs.push_back({object + "_" + std::to_string(seed), object, seed});
  return jobs;
}

}  // namespace servotree::sim_servo
