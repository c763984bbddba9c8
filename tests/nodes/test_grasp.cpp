// Grasp and IsHolding judge from the measured finger width alone, as on a real gripper.
#include <gtest/gtest.h>

#include "nodes_test_util.hpp"

using namespace servotree;
using nodes::test::Rig;
using nodes::test::treeXml;

TEST(Grasp, FailsWhenTheFingersCloseOnNothing) {
  Rig rig(servo::DemoSet(), 0, false);  // at the home pose, 30 cm above the table: nothing between the fingers
  bt::Tree tree = rig.factory->createTreeFromText(treeXml(R"(<Grasp name="close"/>)"));
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::FAILURE);
  const auto reason = tree.rootBlackboard()->get<std::string>("reason");
  EXPECT_EQ(reason.rfind("closed on nothing (width ", 0), 0u) << reason;
  EXPECT_LT(rig.world->gripperWidth(), rig.context->held.min_m);
  // The settle wait: at least 0.25 s of control periods passed.
  EXPECT_GE(rig.world->time(), 0.25 - 1e-9);
  const auto failures = rig.eventsOf("failure");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].node, "close");
  EXPECT_NE(failures[0].json.find("\"reason\":\"closed on nothing"), std::string::npos) << failures[0].json;
}

TEST(Grasp, ClosedGripperIsCheckedAgainWithoutMoving) {
  Rig rig(servo::DemoSet(), 0, false);
  bt::Tree first = rig.factory->createTreeFromText(treeXml("<Grasp/>"));
  EXPECT_EQ(first.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::FAILURE);
  const double width_m = rig.world->gripperWidth();
  bt::Tree again = rig.factory->createTreeFromText(treeXml("<Grasp/>"));
  const double before_s = rig.world->time();
  EXPECT_EQ(again.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::FAILURE);
  EXPECT_NEAR(rig.world->gripperWidth(), width_m, 2e-4);
  EXPECT_LT(rig.world->time() - before_s, 0.6) << "settled fingers need only the minimum wait";
}

TEST(IsHolding, OpenOrEmptyGripperIsNotHolding) {
  Rig rig(servo::DemoSet(), 0, false);
  bt::Tree open = rig.factory->createTreeFromText(treeXml(R"(<IsHolding name="held"/>)"));
  EXPECT_EQ(open.tickOnce(), bt::NodeStatus::FAILURE);
  EXPECT_NE(open.rootBlackboard()->get<std::string>("reason").find("the gripper is open"), std::string::npos);
  bt::Tree closed = rig.factory->createTreeFromText(treeXml(R"(<Sequence><Grasp/><IsHolding/></Sequence>)"));
  EXPECT_EQ(closed.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::FAILURE);
  bt::Tree check = rig.factory->createTreeFromText(treeXml(R"(<IsHolding/>)"));
  EXPECT_EQ(check.tickOnce(), bt::NodeStatus::FAILURE);
  EXPECT_NE(check.rootBlackboard()->get<std::string>("reason").find("closed on nothing"), std::string::npos);
}
