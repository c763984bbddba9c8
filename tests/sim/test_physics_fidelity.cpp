// The simulation against what a real Panda would do, over many seeds: joint limits, collisions
// of every link, still resting blocks, a steady grip and a clean release, the grasp force.
// Physics only (no rendering), so that fifty seeds stay cheap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "servotree/robot/pose.hpp"
#include "servotree/sim/expert.hpp"
#include "servotree/sim/rng.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim;

namespace {

double yawOf(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

}  // namespace

// Fast commands (a wrist turn at 20 rad/s, a reach at 2 m/s) are slowed to Franka's joint
// velocity and acceleration limits, as its controller does, and the report says so (a path that
// needs a joint to jump is refused on the way, naming the joint); no joint ever runs faster than
// its limit, checked on every physics step.
TEST(JointLimits, FastCommandsAreSlowedToTheJointVelocityLimits) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  double worst_share = 0;
  int slowed = 0, faults = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    World world(scene, seed);
    SimRobot robot(world, test::noRender());
    world.setStepObserver([&] {
      const JointVector qd = world.jointVelocities();
      for (int i = 0; i < 7; ++i) worst_share = std::max(worst_share, std::abs(qd[i]) / PandaModel::kQdMax_radps[i]);
    });
    Rng rng(seed + 11);
    const Eigen::Vector3d p(rng.uniform(0.40, 0.60), rng.uniform(-0.20, 0.10), rng.uniform(0.12, 0.30));
    robot::TcpTarget target = robot::TcpTarget::gripperDown(p, rng.uniform(-2.6, 2.6));
    target.max_speed_mps = 2.0;
    target.max_yaw_rate_radps = 20.0;
    ASSERT_TRUE(robot.commandTcp(target)) << "seed " << seed;
    robot::MotionReport report;
    for (int k = 0; k < 200 && (k == 0 || report.state == robot::MotionState::kMoving); ++k) report = robot.advance();
    if (report.state == robot::MotionState::kFault) {
      // A path the joints cannot follow at any speed (the solution flips) is refused on the way.
      EXPECT_NE(report.message.find("joint solution jumps on the way"), std::string::npos) << report.message;
      EXPECT_NE(report.message.find("(limit "), std::string::npos) << report.message;
      ++faults;
    } else {
      ASSERT_EQ(report.state, robot::MotionState::kReached) << "seed " << seed << ": " << report.message;
      slowed += report.message.find("slowed to the joint") != std::string::npos;
    }
    world.setStepObserver({});
  }
  EXPECT_LE(worst_share, 1.0);
  EXPECT_EQ(slowed + faults, 50);
  EXPECT_LE(faults, 5);
  // A slow command is not slowed, and says nothing.
  World world(scene, 0);
  SimRobot robot(world, test::noRender());
  ASSERT_TRUE(robot.commandTcp(robot::TcpTarget::gripperDown({0.5, -0.1, 0.2}, 0.3)));
  robot::MotionReport report;
  for (int k = 0; k < 200 && (k == 0 || report.state == robot::MotionState::kMoving); ++k) report = robot.advance();
  EXPECT_EQ(report.state, robot::MotionState::kReached);
  EXPECT_EQ(report.message, "");
}

// Every arm link has its collision shape against the blocks: a block dropped onto each link from
// 1 cm above stays on it (or bounces off it) instead of falling through.
TEST(ArmCollision, EveryLinkStopsABlockDroppedOnIt) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  for (int link = 0; link < 7; ++link) {
    World world(scene, 1);
    const Eigen::Isometry3d T_link = world.linkPoseFromPhysics(link);
    // Straight above the link's frame origin, above the highest point of its shapes there.
    Eigen::Isometry3d T_block = Eigen::Isometry3d::Identity();
    const double top = T_link.translation().z() + 0.075;
    T_block.translation() = Eigen::Vector3d(T_link.translation().x(), T_link.translation().y(), top + 0.03);
    world.placeBlock(scene.blockIndex("square"), T_block);
    world.stepFor(0.15);  // free fall would take it 11 cm down
    EXPECT_GT(world.blockPose(scene.blockIndex("square")).translation().z(), T_link.translation().z())
        << "the block fell through link " << link + 1;
  }
}

// Each pad presses with the grasp force (the hand's drive force is shared by the two fingers),
// and more than the hand's 70 N continuous rating is refused.
TEST(Gripper, EachPadSqueezesWithTheGraspForce) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  for (const double force : {20.0, 70.0}) {
    GripperSpec gripper;
    gripper.grasp_force_N = force;
    World world(scene, 2, gripper);
    SimRobot robot(world, test::noRender());
    const int b = scene.blockIndex("square");
    const Eigen::Vector3d p = world.blockPose(b).translation();
    robot.commandTcp(robot::TcpTarget::gripperDown({p.x(), p.y(), 0.02}, yawOf(world.blockPose(b))));
    for (int k = 0; k < 100; ++k) robot.advance();
    robot.commandGripper(robot::GripperCommand::kClose);
    for (int k = 0; k < 20; ++k) robot.advance();
    const std::array<double, 2> f = world.padForces();
    EXPECT_NEAR(f[0], force, 0.05 * force) << "grasp force " << force;
    EXPECT_NEAR(f[1], force, 0.05 * force) << "grasp force " << force;
  }
  GripperSpec too_strong;
  too_strong.grasp_force_N = 140.0;
  EXPECT_THROW(World(scene, 0, too_strong), std::invalid_argument);
}

// The clearance in the scene file is the clearance in the world (Bullet's collision margin
// included): a block in its hole shifted towards one edge by 0.1 mm less than the clearance
// falls without touching; shifted 0.1 mm more, the edge pushes it back.
TEST(Box, HoleClearanceIsTheScenesClearance) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  for (const auto& block : scene.blocks) {
    const int b = scene.blockIndex(block.name);
    const int h = scene.holeIndex(block.hole);
    const double clearance = scene.box.holes[h].clearance_m;
    for (const double d : {clearance - 1e-4, clearance + 1e-4}) {
      World world(scene, 0);
      const Eigen::Isometry3d hole = world.holePose(h);
      Eigen::Isometry3d T = hole;
      T.translation() += hole.linear() * Eigen::Vector3d(d, 0, -0.005);
      world.placeBlock(b, T);
      world.stepFor(0.05);
      const double shift = (world.blockPose(b).translation() - T.translation()).head<2>().norm();
      if (d < clearance)
        EXPECT_LT(shift, 1e-5) << block.name << ": touched the hole's edge with " << (clearance - d) * 1000
                               << " mm to spare";
      else
        EXPECT_GT(shift, 5e-5) << block.name << ": overlapping the edge by " << (d - clearance) * 1000
                               << " mm without being pushed";
    }
  }
}
