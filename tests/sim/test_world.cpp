#include <gtest/gtest.h>

#include "servotree/sim/world.hpp"
#include "sim_test_util.hpp"

using namespace servotree::sim;

namespace {

Eigen::Isometry3d above(const Eigen::Isometry3d& T_base_hole, double height_m, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = T_base_hole.translation() + Eigen::Vector3d(0, 0, height_m);
  T.linear() = T_base_hole.linear() * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

}  // namespace

TEST(World, BlocksComeToRestOnTheTable) {
  World world(test::shippedScene("shape_sorting"), 3);
  world.stepFor(1.0);
  for (int i = 0; i < world.blockCount(); ++i) {
    EXPECT_LT(world.blockLinearVelocity(i).norm(), 1e-3) << world.scene().blocks[i].name;
    EXPECT_NEAR(world.blockPose(i).translation().z(), world.scene().blocks[i].height_m / 2, 1.5e-3);
    EXPECT_TRUE(world.blockStatus(i).resting_on_table);
    EXPECT_FALSE(world.blockStatus(i).inside_box);
  }
}

TEST(World, TowerStandsWhenNothingTouchesIt) {
  World world(test::shippedScene("tower"), 4);
  const double top_before = [&] {
    double z = 0;
    for (int i = 0; i < world.blockCount(); ++i) z = std::max(z, world.blockPose(i).translation().z());
    return z;
  }();
  world.stepFor(1.0);
  double top_after = 0;
  for (int i = 0; i < world.blockCount(); ++i) top_after = std::max(top_after, world.blockPose(i).translation().z());
  EXPECT_NEAR(top_after, top_before, 3e-3);
}

TEST(World, BlockReleasedAboveItsOwnHoleFallsIn) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  for (int b = 0; b < 3; ++b) {
    World world(scene, 1);
    const int hole = scene.holeIndex(scene.blocks[b].hole);
    world.placeBlock(b, above(world.holePose(hole), scene.blocks[b].height_m / 2 + 0.01, 0.0));
    world.stepFor(1.5);
    const BlockStatus s = world.blockStatus(b);
    EXPECT_TRUE(s.inserted) << scene.blocks[b].name;
    EXPECT_EQ(s.hole_passed, scene.blocks[b].hole);
    EXPECT_LT(world.blockPose(b).translation().z(), world.lidTopZ() - scene.box.lid_thickness_m);
  }
}

// A block that has lain still long enough to sleep, then placed by hand, wakes and falls from
// the first step: it does not hang where it was put, even for a step.
TEST(World, ASleepingBlockPlacedByHandFallsIn) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  World world(scene, 1);
  world.stepFor(2.0);
  const Eigen::Vector3d on_table = world.blockPose(0).translation();
  world.stepFor(0.5);
  ASSERT_EQ((world.blockPose(0).translation() - on_table).norm(), 0.0) << "the block should be asleep";
  const int hole = scene.holeIndex(scene.blocks[0].hole);
  world.placeBlock(0, above(world.holePose(hole), scene.blocks[0].height_m / 2 + 0.01, 0.0));
  world.step();
  EXPECT_LT(world.blockLinearVelocity(0).z(), 0.0) << "falling from the first step";
  world.stepFor(1.5);
  EXPECT_TRUE(world.blockStatus(0).inserted);
  EXPECT_LT(world.blockPose(0).translation().z(), world.lidTopZ() - scene.box.lid_thickness_m);
}

TEST(World, BlockReleasedAboveAWrongHoleStaysOnTheLid) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  // The square cube and the cylinder are both too big for the triangle hole; the triangle
  // prism does not fit the circle; the cube does not fit the circle.
  const std::pair<const char*, const char*> cases[] = {
      {"square", "triangle"}, {"circle", "triangle"}, {"triangle", "circle"}, {"square", "circle"}};
  for (const auto& [block_name, hole_name] : cases) {
    World world(scene, 1);
    const int b = scene.blockIndex(block_name);
    world.placeBlock(b, above(world.holePose(scene.holeIndex(hole_name)), scene.blocks[b].height_m / 2 + 0.01, 0.3));
    world.stepFor(1.5);
    const BlockStatus s = world.blockStatus(b);
    EXPECT_FALSE(s.inside_box) << block_name << " over " << hole_name;
    EXPECT_TRUE(s.hole_passed.empty());
    EXPECT_GT(world.blockPose(b).translation().z(), world.lidTopZ()) << block_name << " over " << hole_name;
  }
}

TEST(World, SameSeedGivesTheSameStates) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  World a(scene, 9), b(scene, 9);
  a.stepFor(0.5);
  b.stepFor(0.5);
  const auto va = a.stateVector(), vb = b.stateVector();
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i) EXPECT_NEAR(va[i], vb[i], 1e-9);
}
