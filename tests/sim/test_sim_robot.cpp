#include <gtest/gtest.h>

#include "servotree/robot/pose.hpp"
#include "servotree/sim/expert.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim;

namespace {

using test::noRender;

robot::MotionState runUntilDone(SimRobot& robot, int max_steps = 400) {
  robot::MotionReport r;
  for (int i = 0; i < max_steps; ++i) {
    r = robot.advance();
    if (r.state != robot::MotionState::kMoving && !r.gripper_moving) return r.state;
  }
  return r.state;
}

}  // namespace

TEST(SimRobot, ReachesAGripperDownTargetWithinAMillimetre) {
  World world(test::shippedScene("shape_sorting"), 1);
  SimRobot robot(world, noRender());
  const Eigen::Vector3d goal(0.45, -0.10, 0.20);
  ASSERT_TRUE(robot.commandTcp(robot::TcpTarget::gripperDown(goal, 0.6)));
  EXPECT_EQ(runUntilDone(robot), robot::MotionState::kReached);
  const robot::Observation o = robot.observe();
  EXPECT_LT((o.T_base_tcp.translation() - goal).norm(), 1e-3);
  EXPECT_NEAR(robot::wrapAngle(robot::yawOfGripperDown(o.T_base_tcp) - 0.6), 0.0, 0.5 * M_PI / 180);
  EXPECT_TRUE(o.rgb.empty());  // rendering off
  EXPECT_GT(o.stamp_s, 0.0);
}

TEST(SimRobot, ArmMovesThroughSimulatedMotionNotJumps) {
  World world(test::shippedScene("shape_sorting"), 1);
  SimRobot robot(world, noRender());
  ASSERT_TRUE(robot.commandTcp(robot::TcpTarget::gripperDown({0.55, 0.10, 0.25}, 0.0)));
  JointVector previous = world.jointPositions();
  for (int i = 0; i < 100; ++i) {
    robot.advance();
    const JointVector q = world.jointPositions();
    for (int j = 0; j < 7; ++j) EXPECT_LE(std::abs(q[j] - previous[j]), PandaModel::kQdMax_radps[j] * robot.controlPeriod());
    previous = q;
  }
}

TEST(SimRobot, RefusesTargetsOutsideTheWorkspaceAndUnreachableOnes) {
  World world(test::shippedScene("shape_sorting"), 1);
  SimRobot robot(world, noRender());
  const JointVector before = world.jointPositions();
  const robot::CommandResult below = robot.commandTcp(robot::TcpTarget::gripperDown({0.5, 0.0, -0.05}, 0.0));
  EXPECT_FALSE(below);
  EXPECT_EQ(below.error, "target z = -0.050 m is below the workspace minimum 0.000 m");
  robot::Workspace wide;
  wide.min_m = {-2, -2, -1};
  wide.max_m = {2, 2, 2};
  SimRobotOptions o = noRender();
  o.workspace = wide;
  SimRobot wide_robot(world, o);
  const robot::CommandResult far = wide_robot.commandTcp(robot::TcpTarget::gripperDown({1.5, 0.0, 0.2}, 0.0));
  EXPECT_FALSE(far);
  EXPECT_NE(far.error.find("unreachable"), std::string::npos);
  for (int i = 0; i < 5; ++i) robot.advance();
  EXPECT_LT((world.jointPositions() - before).cwiseAbs().maxCoeff(), 1e-3);  // nothing moved
}

TEST(SimRobot, PushingIntoTheTableIsReportedBlocked) {
  robot::Workspace ws;
  ws.min_m.z() = -0.05;
  World world(test::shippedScene("shape_sorting"), 1);
  SimRobotOptions o = noRender();
  o.workspace = ws;
  SimRobot robot(world, o);
  ASSERT_TRUE(robot.commandTcp(robot::TcpTarget::gripperDown({0.45, 0.15, -0.04}, 0.0)));
  EXPECT_EQ(runUntilDone(robot, 600), robot::MotionState::kBlocked);
  EXPECT_GT(world.T_base_tcp().translation().z(), -0.01);  // the fingertips stopped on the table
}

TEST(SimRobot, ClosedGripperHoldsABlockWhileLifting10cmAndMoving20cm) {
  World world(test::shippedScene("shape_sorting"), 2);
  SimRobot robot(world, noRender());
  const int b = world.scene().blockIndex("square");
  const Eigen::Isometry3d T_block = world.blockPose(b);
  const double yaw = std::atan2(T_block.linear()(1, 0), T_block.linear()(0, 0));
  const Eigen::Vector3d p = T_block.translation();
  auto go = [&](const Eigen::Vector3d& target) {
    ASSERT_TRUE(robot.commandTcp(robot::TcpTarget::gripperDown(target, yaw)));
    ASSERT_EQ(runUntilDone(robot), robot::MotionState::kReached);
  };
  go({p.x(), p.y(), 0.10});
  go({p.x(), p.y(), 0.02});
  robot.commandGripper(robot::GripperCommand::kClose);
  runUntilDone(robot);
  EXPECT_NEAR(robot.observe().gripper_width_m, world.scene().blocks[b].size_m, 1.5e-3);  // width sensing
  go({p.x(), p.y(), 0.12});
  go({p.x(), p.y() + 0.20, 0.12});
  const Eigen::Vector3d tcp = world.T_base_tcp().translation();
  const Eigen::Vector3d block = world.blockPose(b).translation();
  EXPECT_NEAR(block.z(), 0.12, 0.005);                         // lifted with the hand
  EXPECT_LT((block - tcp).head<2>().norm(), 0.005);            // and carried along
  robot.commandGripper(robot::GripperCommand::kOpen);
  runUntilDone(robot);
  world.stepFor(1.0);
  EXPECT_NEAR(world.blockPose(b).translation().z(), world.scene().blocks[b].height_m / 2, 2e-3);  // dropped
}

TEST(SimRobot, HeavyBlockSlipsOutOfTheGrip) {
  SceneSpec scene = test::shippedScene("shape_sorting");
  const int b = scene.blockIndex("square");
  scene.blocks[b].mass_kg = 8.0;  // weight beyond what 20 N per pad can hold by friction (about 3.9 kg)
  World world(scene, 2);
  SimRobot robot(world, noRender());
  const Eigen::Vector3d p = world.blockPose(b).translation();
  const double yaw = std::atan2(world.blockPose(b).linear()(1, 0), world.blockPose(b).linear()(0, 0));
  robot.commandTcp(robot::TcpTarget::gripperDown({p.x(), p.y(), 0.02}, yaw));
  runUntilDone(robot);
  robot.commandGripper(robot::GripperCommand::kClose);
  runUntilDone(robot);
  robot.commandTcp(robot::TcpTarget::gripperDown({p.x(), p.y(), 0.12}, yaw));
  runUntilDone(robot);
  EXPECT_LT(world.blockPose(b).translation().z(), 0.05);
}

TEST(SimRobot, OpeningTheGripperLetsTheBlockDropWithoutAKick) {
  // The squeeze must vanish when the fingers open, not push the block sideways (a few
  // millimetres jam it in its hole).
  const SceneSpec scene = test::shippedScene("shape_sorting");
  for (const int seed : {75, 79}) {
    World world(scene, seed);
    SimRobot robot(world, noRender());
    Expert expert(robot, "square");
    while (expert.phase() != ExpertPhase::kRelease && !expert.finished()) expert.step();
    ASSERT_EQ(expert.phase(), ExpertPhase::kRelease) << "seed " << seed;
    const Eigen::Isometry3d T_before = world.blockPose(expert.block());
    world.stepFor(0.1);
    const Eigen::Isometry3d T_after = world.blockPose(expert.block());
    const Eigen::Matrix3d R = T_before.linear().transpose() * T_after.linear();
    EXPECT_LT((T_after.translation() - T_before.translation()).head<2>().norm(), 0.5e-3) << "seed " << seed;
    EXPECT_LT(std::abs(std::atan2(R(1, 0), R(0, 0))), 0.005) << "seed " << seed;
    EXPECT_LT(T_after.translation().z(), T_before.translation().z() - 0.01) << "seed " << seed;  // it fell
  }
}

TEST(SimRobot, FaultHookDropsTheCarriedBlock) {
  World world(test::shippedScene("shape_sorting"), 2);
  FaultSpec fault;
  fault.probability = 1.0;
  fault.seed = 7;
  world.setFault(fault);
  SimRobot robot(world, noRender());
  Expert expert(robot, "circle");
  const EpisodeResult r = expert.run();
  EXPECT_EQ(world.faultsFired(), 1);
  EXPECT_FALSE(r.success);
}

TEST(SimRobot, CarryFaultDropsTheBlockAfterLiftOffAndShowsInTheGripperWidth) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  for (std::uint64_t seed : {3u, 4u, 5u}) {
    World world(scene, seed);
    world.setFault(parseFaultSpec("drop:p=1,seed=" + std::to_string(seed)));
    SimRobot robot(world, noRender());
    Expert expert(robot, "square");
    const int block = expert.block();
    const double rest_z = world.blockPose(block).translation().z();
    double block_z_at_drop = NAN, width_after = NAN;
    bool was_held = false;
    while (!expert.finished()) {
      expert.step();
      const bool held = world.gripperClosedCommand() && world.gripperWidth() > 0.004 && world.gripperWidth() < 0.07;
      if (held) was_held = true;
      if (was_held && std::isnan(block_z_at_drop) && world.faultsFired() == 1) {
        block_z_at_drop = world.blockPose(block).translation().z();
        robot.advance();
        robot.advance();
        width_after = world.gripperWidth();
      }
    }
    EXPECT_EQ(world.faultsFired(), 1) << "seed " << seed;
    EXPECT_GT(block_z_at_drop, rest_z + 0.005) << "seed " << seed << ": dropped before lift-off";
    EXPECT_GT(width_after, 0.05) << "seed " << seed << ": the fingers opened, the width shows it";
    EXPECT_FALSE(judgeBlock(world, block).success) << "seed " << seed;
  }
}

TEST(SimRobot, FaultTextIsParsedOrRefusedWithTheReason) {
  const FaultSpec f = parseFaultSpec("drop:p=0.25,seed=9,min_s=0.2,max_s=1");
  EXPECT_DOUBLE_EQ(f.probability, 0.25);
  EXPECT_EQ(f.seed, 9u);
  EXPECT_EQ(f.window, FaultWindow::kCarry);
  EXPECT_DOUBLE_EQ(f.max_delay_s, 1.0);
  EXPECT_EQ(parseFaultSpec("drop:p=1,at=grasp").window, FaultWindow::kAfterGrasp);
  EXPECT_EQ(parseFaultSpec("drop:p=1,max=1").max_faults, 1);
  for (const char* bad : {"slip:p=1", "drop:p=2", "drop:seed=1", "drop:p=x", "drop:p=1,when=now", "drop:p=1,min_s=2,max_s=1"})
    EXPECT_THROW(parseFaultSpec(bad), std::invalid_argument) << bad;
}

TEST(Expert, InsertsEachBlockThroughItsOwnHole) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  for (const char* name : {"square", "circle", "triangle"}) {
    World world(scene, 12);
    SimRobot robot(world, noRender());
    Expert expert(robot, name);
    const EpisodeResult r = expert.run();
    EXPECT_TRUE(r.success) << name << ": " << r.failure;
    EXPECT_EQ(r.hole_passed, name);
    EXPECT_FALSE(r.fell_off_table);
  }
}

TEST(Expert, SameSeedGivesTheSameEpisode) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  std::vector<double> first;
  for (int run = 0; run < 2; ++run) {
    World world(scene, 5);
    SimRobot robot(world, noRender());
    Expert expert(robot, "triangle");
    expert.run();
    const auto v = world.stateVector();
    if (run == 0) {
      first = v;
      continue;
    }
    ASSERT_EQ(v.size(), first.size());
    for (std::size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v[i], first[i], 1e-9);
  }
}

TEST(Expert, UnknownBlockIsRejected) {
  World world(test::shippedScene("shape_sorting"), 1);
  SimRobot robot(world, noRender());
  EXPECT_THROW(Expert(robot, "hexagon"), std::invalid_argument);
}
