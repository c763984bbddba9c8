// The tight shape sorter (shape_sorting_tight, 1 mm clearance per side): a peg-in-hole, where
// the expert lowers each block into its hole before letting go (physics only).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "servotree/sim/expert.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim;

TEST(ExpertTight, LowersEveryBlockIntoItsOneMillimetreHole) {
  const SceneSpec scene = test::shippedScene("shape_sorting_tight");
  for (const HoleSpec& h : scene.box.holes) ASSERT_DOUBLE_EQ(h.clearance_m, 0.001) << h.name;
  int inserted = 0;
  std::string failures;
  for (std::uint64_t seed = 0; seed < 51; ++seed) {
    const BlockSpec& block = scene.blocks[seed % scene.blocks.size()];
    World world(scene, seed);
    SimRobot robot(world, test::noRender());
    Expert expert(robot, block.name);
    // Where the block's bottom is when the fingers start to open: inside the hole, not above it.
    double bottom_at_release = INFINITY;
    while (!expert.finished()) {
      expert.step();
      if (expert.phase() == ExpertPhase::kRelease && bottom_at_release == INFINITY)
        bottom_at_release = world.blockPose(expert.block()).translation().z() - block.height_m / 2;
    }
    for (int k = 0; k < 20; ++k) robot.advance();  // let it come to rest, as Expert::run() does
    const EpisodeResult r = judgeBlock(world, expert.block());
    // Most go the whole 8 mm; a block that jams on an edge on the way is let go where it stuck
    // (one triangle of these 51, 3.9 mm deep), still inside the hole.
    EXPECT_LT(bottom_at_release, world.lidTopZ() - 0.002) << "seed " << seed << " " << block.name;
    if (r.success && expert.phase() == ExpertPhase::kDone) ++inserted;
    else failures += "seed " + std::to_string(seed) + " " + block.name + ": " + (expert.failure().empty() ? r.failure : expert.failure()) + "\n";
  }
  EXPECT_EQ(inserted, 51) << failures;
}
