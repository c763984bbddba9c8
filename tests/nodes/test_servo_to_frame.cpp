// ServoToFrame drives the simulated arm one control step per tick; halting it stops the arm.
#include <gtest/gtest.h>

#include "nodes_test_util.hpp"

using namespace servotree;
using nodes::test::recordedPool;
using nodes::test::Rig;
using nodes::test::treeXml;

TEST(ServoToFrame, HaltedMidwayLeavesTheArmStopped) {
  Rig rig(recordedPool({"square"}));
  bt::Tree tree =
      rig.factory->createTreeFromText(treeXml(R"(<ServoToFrame name="reach" demo="square_0" part="grasp"/>)"));
  // Tick until the arm is on its way to the block, as a parent would before halting.
  const Eigen::Vector3d start = rig.world->T_base_tcp().translation();
  bool moving = false;
  for (int i = 0; i < 200 && !moving; ++i) {
    ASSERT_EQ(tree.tickOnce(), bt::NodeStatus::RUNNING) << "tick " << i;
    moving = (rig.world->T_base_tcp().translation() - start).norm() > 0.01 &&
             rig.world->jointVelocities().norm() > 0.05;
  }
  ASSERT_TRUE(moving) << "the servo never got the arm moving";
  const int steps = tree.rootBlackboard()->get<int>("servo_steps");
  EXPECT_GT(steps, 0);
  tree.haltTree();

  // The arm holds where the halt found it: it was moving, so it may still give a little while
  // the joint motors stop it, and then nothing moves it any more; no motion is reported at all.
  const Eigen::Vector3d at_halt = rig.world->T_base_tcp().translation();
  for (int i = 0; i < 10; ++i) EXPECT_EQ(rig.robot->advance().state, robot::MotionState::kIdle) << "advance " << i;
  EXPECT_LT((rig.world->T_base_tcp().translation() - at_halt).norm(), 0.005);
  const Eigen::Isometry3d rest = rig.world->T_base_tcp();
  for (int i = 0; i < 10; ++i) EXPECT_EQ(rig.robot->advance().state, robot::MotionState::kIdle) << "advance " << i + 10;
  EXPECT_LT((rig.world->T_base_tcp().translation() - rest.translation()).norm(), 1e-4);
  EXPECT_LT(rig.world->jointVelocities().norm(), 0.01);
}

TEST(ServoToFrame, AStartViewBeyondTheArmsReachIsPassedAndTheBlockGripped) {
  // The demo started its view 30 cm above the table; this robot's workspace ends at 25 cm, so
  // every goal towards that view is refused. The view's fit says where the block is: the part
  // goes on from there and closes the fingers on the block.
  Rig rig(recordedPool({"square"}), 0, true, [](sim::SimRobotOptions& o) { o.workspace.max_m.z() = 0.25; });
  rig.moveBlock("square", 0.02, -0.01, 5 * M_PI / 180);
  bt::Tree tree =
      rig.factory->createTreeFromText(treeXml(R"(<ServoToFrame name="reach" demo="square_0" part="grasp"/>)"));
  ASSERT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::SUCCESS)
      << tree.rootBlackboard()->get<std::string>("reason");
  EXPECT_TRUE(rig.context->holding(rig.world->gripperWidth())) << "finger opening " << rig.world->gripperWidth();
  EXPECT_LT(rig.world->T_base_tcp().translation().z(), 0.25 + 1e-6);
}
