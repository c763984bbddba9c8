// What a demonstration pool (`servotree record --seeds ... --objects ...`) holds: one expert
// demonstration per (scene seed, block) in POOL/<object>_<seed>/, recorded with one set of
// settings. The seed list is util::parseSeedList.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "servotree/sim/scene.hpp"

namespace servotree::sim_servo {

/// What every demo of a pool is recorded with; the index refuses a run whose settings differ
/// from the pool's.
struct PoolSettings {
  std::string scene;  ///< the scene's name (what the demos' `task` says)
  int width_px = 256;
  int height_px = 256;
  bool depth_noise = false;  ///< depth rendered with the D435-like noise model (--depth-noise d435)

  bool operator==(const PoolSettings& other) const {
    return scene == other.scene && width_px == other.width_px && height_px == other.height_px &&
           depth_noise == other.depth_noise;
  }
  bool operator!=(const PoolSettings& other) const { return !(*this == other); }
};

/// The blocks of `--objects`: "all" (the scene's blocks, in scene order) or a comma list, repeats
/// dropped. False with `error` naming the unknown block and listing the scene's blocks.
bool parseObjectList(const std::string& text, const sim::SceneSpec& scene, std::vector<std::string>& objects,
                     std::string& error);

/// The scene's blocks, in scene order (what "all" names).
std::vector<std::string> allBlocks(const sim::SceneSpec& scene);

struct PoolJob {
  std::string name;  ///< folder name in the pool: <object>_<seed>
  std::string object;
  std::uint64_t seed = 0;
};

/// Seed-major (every block of the first seed, then the next seed), so that an interrupted pool
/// holds whole seeds.
std::vector<PoolJob> makeJobs(const std::vector<std::uint64_t>& seeds, const std::vector<std::string>& objects);

}  // namespace servotree::sim_servo
