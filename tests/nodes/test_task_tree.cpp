// A task tree built from XML text over the task nodes inserts the block the camera sees into its
// hole in the simulation: select, servo to the grasp, grasp, insert, go home, and then no
// demonstration matches any more. The simulator judges the block after the tree ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "nodes_test_util.hpp"

using namespace servotree;
using nodes::test::recordedPool;
using nodes::test::Rig;
using nodes::test::treeXml;

TEST(TaskTree, SelectServoGraspInsertPutsTheBlockInViewIntoItsHole) {
  Rig rig(recordedPool({"square", "circle", "triangle"}));
  rig.putOutOfView("circle", 0.40);
  rig.putOutOfView("triangle", 0.52);
  // The square is not quite where its demo saw it: the servo has to find it.
  rig.moveBlock("square", 0.008, -0.006, 10 * M_PI / 180);
  const int square = nodes::test::shapeSorting().blockIndex("square");

  bt::Tree tree = rig.factory->createTreeFromText(treeXml(R"(
    <Sequence>
      <AnyDemoMatches name="left_before"/>
      <SelectDemo name="pick"/>
      <ServoToFrame name="reach" demo="{demo}" part="grasp"/>
      <Grasp name="close"/>
      <IsHolding name="held"/>
      <Insert name="place" demo="{demo}"/>
      <GoHome name="home"/>
      <Inverter><AnyDemoMatches name="left_after"/></Inverter>
    </Sequence>)"));
  const bt::NodeStatus status = tree.tickWhileRunning(std::chrono::milliseconds(0));
  for (const nodes::StepEvent& e : rig.events) std::cout << e.node << " [" << e.kind << "] " << e.message << "\n";
  std::string reason;
  if (status != bt::NodeStatus::SUCCESS) reason = tree.rootBlackboard()->get<std::string>("reason");
  EXPECT_EQ(status, bt::NodeStatus::SUCCESS) << reason;
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("demo"), "square_0");

  rig.world->stepFor(1.0);  // let the block settle before judging
  const sim::BlockStatus s = rig.world->blockStatus(square);
  EXPECT_TRUE(s.inserted) << "hole passed: '" << s.hole_passed << "', inside box " << s.inside_box;

  // Every node reported its step; the two checks saw the block, then its absence.
  const auto checks = rig.eventsOf("check");
  ASSERT_GE(checks.size(), 2u);
  EXPECT_EQ(checks.front().node, "left_before");
  EXPECT_NE(checks.front().json.find("\"match\":true"), std::string::npos) << checks.front().json;
  EXPECT_EQ(checks.back().node, "left_after");
  EXPECT_NE(checks.back().json.find("\"match\":false"), std::string::npos) << checks.back().json;
  for (const char* kind : {"select", "servo", "grasp", "insert", "home"}) EXPECT_FALSE(rig.eventsOf(kind).empty()) << kind;
}

// A block that leaves the fingers during the carry shows in the measured width; Insert stops
// there with the reason, before any release.
TEST(Insert, BlockDroppedWhileCarryingFailsWithTheWidth) {
  Rig rig(recordedPool({"square"}));
  rig.world->setFault(sim::parseFaultSpec("drop:p=1,seed=3"));
  bt::Tree tree = rig.factory->createTreeFromText(treeXml(R"(
    <Sequence>
      <ServoToFrame demo="square_0" part="grasp"/>
      <Grasp/>
      <Insert name="place" demo="square_0"/>
    </Sequence>)"));
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::FAILURE);
  const auto reason = tree.rootBlackboard()->get<std::string>("reason");
  EXPECT_EQ(reason.rfind("dropped while carrying (width ", 0), 0u) << reason;
  EXPECT_EQ(rig.world->faultsFired(), 1);
  const auto failures = rig.eventsOf("failure");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].node, "place");
  EXPECT_TRUE(rig.eventsOf("insert").empty());
  EXPECT_FALSE(rig.world->blockStatus(nodes::test::shapeSorting().blockIndex("square")).inserted);
}

// Without a retreat part in the demo, Insert backs off straight up after the release.
TEST(Insert, DemoWithoutRetreatBacksOffStraightUp) {
  servo::Demonstration demo = nodes::test::recordedDemo("square");
  demo.frames.erase(std::remove_if(demo.frames.begin(), demo.frames.end(),
                                   [](const servo::DemoFrame& f) { return f.part == "retreat"; }),
                    demo.frames.end());
  Rig rig(servo::DemoSet::fromDemonstrations({demo}));
  bt::Tree tree = rig.factory->createTreeFromText(treeXml(R"(
    <Sequence>
      <ServoToFrame demo="square_0" part="grasp"/>
      <Grasp/>
      <Insert demo="square_0" back_off_m="0.06"/>
    </Sequence>)"));
  ASSERT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::SUCCESS)
      << tree.rootBlackboard()->get<std::string>("reason");
  const auto inserts = rig.eventsOf("insert");
  ASSERT_EQ(inserts.size(), 1u);
  EXPECT_NE(inserts[0].json.find("\"retreat\":\"straight_up\""), std::string::npos) << inserts[0].json;
  // The back-off ends 6 cm above the last insert frame (the release pose), within the servo's tolerance.
  const Eigen::Vector3d p_last = demo.frames.back().T_base_tcp.translation();
  const Eigen::Vector3d p_now = rig.world->T_base_tcp().translation();
  EXPECT_NEAR(p_now.z() - p_last.z(), 0.06, 0.005);
  EXPECT_LT((p_now - p_last).head<2>().norm(), 0.005);
  rig.world->stepFor(1.0);
  EXPECT_TRUE(rig.world->blockStatus(nodes::test::shapeSorting().blockIndex("square")).inserted);
}
