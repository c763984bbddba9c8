#include <gtest/gtest.h>

#include "servotree/sim/block_verdict.hpp"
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

// The sceptic's rule: in the box through its own hole is not enough. A block too tall for the
// box stands on the table inside it with its top still in the hole (its centre is below the lid,
// so a check of the centre would count it): jammed, not inserted.
TEST(World, ABlockStuckInItsOwnHoleIsJammedNotInserted) {
  SceneSpec scene = test::shippedScene("shape_sorting");
  const int b = scene.blockIndex("square");
  scene.box.outer_size_m.z() = 0.05;  // 4 cm below the lid, for a block 6 cm tall
  scene.blocks[b].height_m = 0.06;
  World world(scene, 1);
  const int hole = scene.holeIndex("square");
  world.placeBlock(b, above(world.holePose(hole), scene.blocks[b].height_m / 2 + 0.01, 0.0));
  world.stepFor(2.0);
  const BlockStatus s = world.blockStatus(b);
  EXPECT_EQ(s.hole_passed, "square");
  EXPECT_TRUE(s.inside_box);  // its centre is below the lid's underside
  EXPECT_TRUE(s.at_rest);
  EXPECT_FALSE(s.wholly_inside);
  EXPECT_FALSE(s.inserted);
  EXPECT_EQ(std::string(toString(judgeBlock(s, {}))), "jammed");
}

// Still falling inside the box is not inserted yet; once it lies still it is.
TEST(World, ABlockInsideTheBoxCountsOnlyOnceAtRest) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  World world(scene, 1);
  const int b = scene.blockIndex("circle");
  const Eigen::Isometry3d T_hole = world.holePose(scene.holeIndex("circle"));
  world.placeBlock(b, above(T_hole, scene.blocks[b].height_m / 2 + 0.005, 0.0));
  bool seen_falling_inside = false;
  for (int i = 0; i < 200 && !world.blockStatus(b).inserted; ++i) {
    world.step();
    const BlockStatus s = world.blockStatus(b);
    if (s.wholly_inside && !s.at_rest) {
      seen_falling_inside = true;
      EXPECT_FALSE(s.inserted) << "step " << i;
    }
  }
  EXPECT_TRUE(seen_falling_inside);
  world.stepFor(1.0);
  EXPECT_TRUE(world.blockStatus(b).inserted);
  EXPECT_TRUE(world.blockStatus(b).at_rest);
}

// A block leaning on the outside of the box, at rest on the table beside it, is not in it.
TEST(World, ABlockRestingAgainstTheBoxIsNotInserted) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  World world(scene, 1);
  const int b = scene.blockIndex("triangle");
  Eigen::Isometry3d T = world.holePose(scene.holeIndex("triangle"));
  // Just outside the box's front wall, on the table.
  T.translation() += T.linear() * Eigen::Vector3d(0, -(scene.box.outer_size_m.y() / 2 + 0.03), 0);
  T.translation().z() = scene.blocks[b].height_m / 2 + 0.002;
  world.placeBlock(b, T);
  world.stepFor(1.5);
  const BlockStatus s = world.blockStatus(b);
  EXPECT_FALSE(s.inside_box);
  EXPECT_FALSE(s.inserted);
  EXPECT_EQ(std::string(toString(judgeBlock(s, {}))), "on_table");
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
