// Recover in the real simulation: the Bullet world, the EGL wrist camera and grasp demos the
// expert recorded. Block poses are set and judged here from the simulator's ground truth; the
// node sees only the wrist camera and the TCP pose. The figures of docs/recover.md are measured
// by bench/nodes/bench_recover.cpp.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "servotree/bt/factory.hpp"
#include "servotree/nodes/recover.hpp"
#include "servotree/robot/pose.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/sim/recorder.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/world.hpp"
#include "recover_rig.hpp"

namespace servotree::nodes {
namespace {

// The expert's demos of the shape-sorting scene, recorded once per program (nodes_test_util.hpp).
using nodes::test::recordedDemo;
using nodes::test::shapeSorting;
servo::DemoSet poolOf(const std::vector<std::string>& blocks) { return nodes::test::recordedPool(blocks); }

std::string recoverTree(const std::string& attributes = "") {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Recover " + attributes +
         "/></BehaviorTree></root>";
}

using Rig = test::RecoverRig;

Eigen::Vector2d centroidPx(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

// The square fell from the fingers between the home view's edge and the sorter box, where the
// camera at the observation pose does not see it. Lifted straight up, the camera sees it below;
// the observation pose shows no square, so Recover goes above the cluster, showing it where the
// demo shows its square, and ends there with the square in view and its demo matching.
TEST(Recover, FindsADroppedBlockOutsideTheObservationViewAndEndsWithItInView) {
  Rig rig(0);
  rig.placeBlock("square", 0.30, 0.08, 0.5);
  ASSERT_EQ(rig.pixelsOf("square"), 0) << "the home view must not see the square";
  ASSERT_TRUE(rig.moveTcp(Eigen::Vector3d(0.30, 0.08, 0.16)));
  rig.robot->commandGripper(robot::GripperCommand::kClose);
  for (int i = 0; i < 10; ++i) rig.robot->advance();
  ASSERT_LT(rig.robot->observe().gripper_width_m, 0.01);

  bt::Tree tree = rig.factory.createTreeFromText(recoverTree());
  ASSERT_EQ(rig.run(tree), bt::NodeStatus::SUCCESS) << tree.rootBlackboard()->get<std::string>("reason") << "\n"
                                                    << rig.messages();
  const auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<std::string>("demo"), "square_0");
  EXPECT_EQ(bb->get<std::string>("object"), "square");
  EXPECT_LE(bb->get<double>("score"), Recover::kDefaultMaxScore);
  EXPECT_EQ(bb->get<int>("clusters_visited"), 1) << rig.messages();

  const robot::Observation o = rig.robot->observe();
  EXPECT_GT(o.gripper_width_m, 0.07) << "the fingers are open";
  const servo::DemoFrame& first = recordedDemo("square").frames[0];
  EXPECT_NEAR(o.T_base_tcp.translation().z(), first.T_base_tcp.translation().z(), 0.003) << "at the observation height";
  EXPECT_LT(robot::rotationDistance(o.T_base_tcp, first.T_base_tcp), 0.02) << "with its orientation";
  const cv::Mat mask = rig.maskOf("square");
  ASSERT_GT(cv::countNonZero(mask), 400) << "the square is in view";
  EXPECT_LT((centroidPx(mask) - centroidPx(first.mask)).norm(), 12.0) << "where the demo shows it";
  EXPECT_LE(rig.scoreNow("square_0"), Recover::kDefaultMaxScore);
  EXPECT_LT((rig.world->blockPose(rig.block("square")).translation().head<2>() - Eigen::Vector2d(0.30, 0.08)).norm(), 0.005)
      << "the search never touched the block";
  bool seen_from_lift = false;
  for (const StepEvent& e : rig.events) seen_from_lift |= e.message.find("seen from lift") != std::string::npos;
  EXPECT_TRUE(seen_from_lift) << rig.messages();
}

// Nothing lost: from wherever the failed step left the arm, Recover lifts, goes to the
// observation pose and, the demo matching there, succeeds without searching.
TEST(Recover, SucceedsAtTheObservationPoseWhenADemoMatchesThere) {
  Rig rig(0);
  ASSERT_TRUE(rig.moveTcp(Eigen::Vector3d(0.45, -0.05, 0.12)));
  bt::Tree tree = rig.factory.createTreeFromText(recoverTree());
  ASSERT_EQ(rig.run(tree), bt::NodeStatus::SUCCESS) << rig.messages();
  EXPECT_EQ(tree.rootBlackboard()->get<int>("clusters_visited"), 0);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("demo"), "square_0");
  const Eigen::Isometry3d T = rig.robot->observe().T_base_tcp;
  EXPECT_LT((T.translation() - recordedDemo("square").frames[0].T_base_tcp.translation()).norm(), 0.003);
}

// The square is gone from every table position the robot can see. The clusters (the other two
// blocks and whatever else is block-sized) are visited as far as the workspace allows, a refused
// pose is skipped with a note, and the node fails with the search's summary.
TEST(Recover, FailsWithTheSearchSummaryWhenNoClusterMatchesAndSkipsRefusedPoses) {
  sim::SimRobotOptions options;
  options.workspace.max_m.x() = 0.65;  // the pose that shows the triangle lies beyond
  Rig rig(0, poolOf({"square"}), options);
  rig.placeBlock("square", 0.95, 0.50);
  bt::Tree tree = rig.factory.createTreeFromText(recoverTree());
  ASSERT_EQ(rig.run(tree), bt::NodeStatus::FAILURE) << rig.messages();
  const std::string reason = tree.rootBlackboard()->get<std::string>("reason");
  EXPECT_NE(reason.find("searched 1 clusters, best score "), std::string::npos) << reason;
  EXPECT_NE(reason.find("above max_score " + formatShort(Recover::kDefaultMaxScore)), std::string::npos) << reason;
  EXPECT_NE(reason.find("skipped"), std::string::npos) << reason;
  EXPECT_NE(reason.find("above the workspace maximum 0.650 m"), std::string::npos) << reason;
  EXPECT_EQ(tree.rootBlackboard()->get<int>("clusters_visited"), 1);
}

// A stack is taller than one block: the default search leaves it out as the box walls are left
// out; with max_object_height_m raised (the tower tree's setting) it is an object to look at.
TEST(Recover, SearchesAStackOnlyWhenTallObjectsAreAllowed) {
  const auto visited = [](double max_height_m, std::string& messages) {
    Rig rig(0, poolOf({"square"}));
    rig.placeBlock("triangle", 0.95, 0.50);  // far out of reach and view
    rig.placeBlock("square", 0.95, -0.50);
    rig.placeBlock("circle", 0.30, 0.08);    // outside the home view, seen from the lift
    rig.stackOn("square", "circle");
    EXPECT_EQ(rig.pixelsOf("square"), 0) << "the home view must not see the stack";
    EXPECT_TRUE(rig.moveTcp(Eigen::Vector3d(0.30, 0.08, 0.20)));
    bt::Tree tree = rig.factory.createTreeFromText(
        recoverTree("max_object_height_m=\"" + std::to_string(max_height_m) + "\""));
    rig.run(tree);
    messages = rig.messages();
    return tree.rootBlackboard()->get<int>("clusters_visited");
  };
  std::string one_block, stacks;
  EXPECT_EQ(visited(0.065, one_block), 0) << one_block;
  EXPECT_GE(visited(0.13, stacks), 1) << stacks;
}

TEST(Recover, HaltingStopsTheArm) {
  Rig rig(0);
  ASSERT_TRUE(rig.moveTcp(Eigen::Vector3d(0.45, -0.05, 0.12)));
  bt::Tree tree = rig.factory.createTreeFromText(recoverTree());
  // Past the fingers' opening, on the way up.
  for (int i = 0; i < 12; ++i) ASSERT_EQ(tree.tickOnce(), bt::NodeStatus::RUNNING);
  const double z_m = rig.robot->observe().T_base_tcp.translation().z();
  ASSERT_GT(z_m, 0.125) << "the lift has begun";
  tree.haltTree();
  for (int i = 0; i < 20; ++i) rig.robot->advance();
  EXPECT_NEAR(rig.robot->observe().T_base_tcp.translation().z(), z_m, 0.003);
}

// A grasp demo with blank images: enough for the checks that run before anything moves.
servo::DemoSet blankPool() {
  servo::Demonstration d;
  d.name = "blank_0";
  d.target_object = "square";
  d.intrinsics = {246, 246, 128, 128, 256, 256};
  servo::DemoFrame f;
  f.part = "grasp";
  f.rgb = cv::Mat(256, 256, CV_8UC3, cv::Scalar(120, 110, 100));
  f.depth_m = cv::Mat(256, 256, CV_32FC1, cv::Scalar(0.3));
  f.mask = cv::Mat(256, 256, CV_8UC1, cv::Scalar(0));
  d.frames.push_back(f);
  return servo::DemoSet::fromDemonstrations({d});
}

TEST(Recover, InvalidPortsAreConfigurationErrors) {
  sim::SimRobotOptions no_camera;
  no_camera.render = false;
  Rig rig(0, blankPool(), no_camera);
  bt::Tree unknown_object = rig.factory.createTreeFromText(recoverTree("objects=\"pyramid\""));
  EXPECT_THROW(unknown_object.tickOnce(), bt::RuntimeError);
  bt::Tree negative = rig.factory.createTreeFromText(recoverTree("max_clusters=\"-1\""));
  EXPECT_THROW(negative.tickOnce(), bt::RuntimeError);
  bt::Tree no_height = rig.factory.createTreeFromText(recoverTree("max_object_height_m=\"0\""));
  try {
    no_height.tickOnce();
    FAIL() << "expected bt::RuntimeError";
  } catch (const bt::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("max_object_height_m must be a positive number"), std::string::npos) << e.what();
  }
  bt::Tree no_mask = rig.factory.createTreeFromText(recoverTree());
  try {
    no_mask.tickOnce();
    FAIL() << "expected bt::RuntimeError";
  } catch (const bt::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("foreground mask"), std::string::npos) << e.what();
  }
  EXPECT_THROW(registerRecover(rig.factory, rig.context), bt::LogicError);
  EXPECT_THROW(registerRecover(rig.factory, nullptr), bt::RuntimeError);
}

}  // namespace
}  // namespace servotree::nodes
