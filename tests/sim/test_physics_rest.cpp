// Still resting blocks over many seeds (physics only, no rendering): what the camera sees of a
// scene at rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "servotree/sim/sim_robot.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim;

namespace {

// After a second of settling, the fastest any block moves in the next half second on each seed;
// a failure names the seed, the block and its speed.
void expectStillOnEverySeed(const std::string& scene_name, std::uint64_t seeds) {
  const SceneSpec scene = test::shippedScene(scene_name);
  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    World world(scene, seed);
    world.stepFor(1.0);
    double fastest = 0;
    int fastest_block = 0;
    world.setStepObserver([&] {
      for (int b = 0; b < world.blockCount(); ++b) {
        const double v = world.blockLinearVelocity(b).norm();
        if (v > fastest) {
          fastest = v;
          fastest_block = b;
        }
      }
    });
    world.stepFor(0.5);
    EXPECT_LT(fastest, 1e-4) << scene_name << " seed " << seed << ": " << scene.blocks[fastest_block].name
                             << " moves at " << fastest * 1000 << " mm/s";
  }
}

}  // namespace

// Resting blocks are still: after a second of settling no block on the table moves faster than
// 0.1 mm/s in the next half second, on every seed (the camera sees a still scene).
TEST(Rest, BlocksOnTheTableAreStillOnEverySeed) { expectStillOnEverySeed("shape_sorting", 60); }

// The same for blocks stacked on each other: before the contact islands, the stack's cold start
// and sleeping, 37 of these 50 towers rocked at up to 20 mm/s.
TEST(Rest, StackedBlocksAreStillOnEverySeed) { expectStillOnEverySeed("tower", 50); }
