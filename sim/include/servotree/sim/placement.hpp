// Seeded initial block poses for a scene: scattered on the table (apart from each other and from
// the box) or stacked as a tower in a random order.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "servotree/sim/scene.hpp"

namespace servotree::sim {

/// One pose per scene block (base frame, block centre), resting on the table or on the block
/// below. Throws SceneError when the placement ranges leave no room for the blocks.
std::vector<Eigen::Isometry3d> drawBlockPoses(const SceneSpec& scene, std::uint64_t seed);

}  // namespace servotree::sim
