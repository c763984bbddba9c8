// The held block over many seeds (physics only): it stays where the fingers took it while it is
// carried, and leaves them without a sideways kick when they open.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "servotree/sim/expert.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim;

namespace {

// What one expert episode showed of the block in the hand and at the release.
struct CarryRecord {
  double largest_step_in_hand_m = 0;  // the block's move relative to the TCP in one physics step
  double weakest_pad_force_N = INFINITY;
  double release_sideways_mps = 0;    // the block's sideways speed before it enters its hole
  bool done = false;
  std::string failure;
};

CarryRecord carry(const SceneSpec& scene, std::uint64_t seed, const BlockSpec& block) {
  World world(scene, seed);
  SimRobot robot(world, test::noRender());
  Expert expert(robot, block.name);
  CarryRecord r;
  bool holding = false, releasing = false, have_previous = false;
  Eigen::Vector3d previous_in_hand = Eigen::Vector3d::Zero();
  world.setStepObserver([&] {
    const int b = expert.block();
    const Eigen::Isometry3d T_base_block = world.blockPose(b);
    if (holding) {
      const Eigen::Vector3d in_hand = (world.T_base_tcp().inverse() * T_base_block).translation();
      if (have_previous) r.largest_step_in_hand_m = std::max(r.largest_step_in_hand_m, (in_hand - previous_in_hand).norm());
      previous_in_hand = in_hand;
      have_previous = true;
      const auto force = world.padForces();
      r.weakest_pad_force_N = std::min({r.weakest_pad_force_N, force[0], force[1]});
    }
    const bool above_hole = T_base_block.translation().z() - block.height_m / 2 > world.lidTopZ();
    if (releasing && above_hole)
      r.release_sideways_mps = std::max(r.release_sideways_mps, world.blockLinearVelocity(b).head<2>().norm());
  });
  int lift_steps = 0;
  while (!expert.finished()) {
    const ExpertPhase phase = expert.phase();
    if (phase == ExpertPhase::kLift) ++lift_steps;
    // From a few control periods into the lift (the squeeze has settled) until the release.
    holding = (phase == ExpertPhase::kLift && lift_steps > 10) || phase == ExpertPhase::kOverHole ||
              phase == ExpertPhase::kInsert;
    if (!holding) have_previous = false;
    releasing = phase == ExpertPhase::kRelease || phase == ExpertPhase::kRetreat;
    expert.step();
  }
  r.done = expert.phase() == ExpertPhase::kDone;
  r.failure = expert.failure();
  return r;
}

}  // namespace

// Carrying: the pads hold their squeeze in every step and the block never shifts in the hand;
// releasing: the block drops straight, with no sideways speed until it is in its hole.
TEST(Holding, TheCarriedBlockStaysInTheHandAndDropsStraightOnEverySeed) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const BlockSpec& block = scene.blocks[seed % scene.blocks.size()];
    const CarryRecord r = carry(scene, seed, block);
    const std::string where = "seed " + std::to_string(seed) + " " + block.name;
    EXPECT_TRUE(r.done) << where << ": " << r.failure;
    EXPECT_LT(r.largest_step_in_hand_m, 5e-5) << where;
    EXPECT_GT(r.weakest_pad_force_N, 10.0) << where;
    EXPECT_LT(r.release_sideways_mps, 2e-3) << where;
  }
}
