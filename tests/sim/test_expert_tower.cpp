// The expert unstacking the tower scene: the top-down order from the true poses, and every block
// inserted in one episode in the same world.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "servotree/sim/expert.hpp"
#include "servotree/sim/placement.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "sim_test_util.hpp"

using namespace servotree::sim;

namespace {

using test::noRender;

// Block names from the top of the seeded stack down, straight from the placement.
std::vector<std::string> seededTopDown(const SceneSpec& scene, std::uint64_t seed) {
  const auto poses = drawBlockPoses(scene, seed);
  std::vector<int> index(poses.size());
  std::iota(index.begin(), index.end(), 0);
  std::sort(index.begin(), index.end(),
            [&](int a, int b) { return poses[a].translation().z() > poses[b].translation().z(); });
  std::vector<std::string> names;
  for (int i : index) names.push_back(scene.blocks[i].name);
  return names;
}

}  // namespace

TEST(ExpertTower, TopDownOrderIsTheSeededStackingOrder) {
  const SceneSpec scene = test::shippedScene("tower");
  std::set<std::vector<std::string>> orders;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    World world(scene, seed);
    world.stepFor(0.5);  // settled: the order comes from where the blocks are, not where they were put
    const std::vector<std::string> order = topDownOrder(world);
    EXPECT_EQ(order, seededTopDown(scene, seed)) << "seed " << seed;
    orders.insert(order);
  }
  EXPECT_GE(orders.size(), 4u);  // the seeds do permute the stack
}

TEST(ExpertTower, UnstacksEveryBlockIntoItsOwnHoleInOneEpisode) {
  const SceneSpec scene = test::shippedScene("tower");
  // Seeds with a different block at the bottom each (triangle, square, circle).
  for (std::uint64_t seed : {0, 1, 5}) {
    World world(scene, seed);
    SimRobot robot(world, noRender());
    const std::vector<std::string> order = topDownOrder(world);
    const SequenceResult r = runSequence(robot, order);
    EXPECT_TRUE(r.success) << "seed " << seed;
    ASSERT_EQ(r.results.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_TRUE(r.results[k].success) << "seed " << seed << " " << order[k] << ": " << r.results[k].failure;
      EXPECT_EQ(r.results[k].hole_passed, order[k]);
    }
  }
}

TEST(ExpertTower, EachBlockHasItsOwnTimeBudget) {
  // Three blocks take about 35 s of simulated time; a per-block timeout of 20 s must not cut
  // the last one short (the budget counts from each Expert's first step, not the world's start).
  const SceneSpec scene = test::shippedScene("tower");
  World world(scene, 2);
  SimRobot robot(world, noRender());
  ExpertOptions options;
  options.timeout_s = 20.0;
  const SequenceResult r = runSequence(robot, topDownOrder(world), options);
  EXPECT_TRUE(r.success) << r.results.back().failure;
  EXPECT_GT(world.time(), 25.0);
}

TEST(ExpertTower, UnknownBlockInASequenceIsRejected) {
  World world(test::shippedScene("tower"), 1);
  SimRobot robot(world, noRender());
  EXPECT_THROW(runSequence(robot, {"square", "hexagon"}), std::invalid_argument);
}
