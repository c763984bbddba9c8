// Shared by the task-node tests: a simulated robot and world behind a TaskContext, demos recorded
// by the scripted expert and turned into the demo format, and a factory with the task nodes.
// Ground truth (block poses and status) is used here to set scenes up and to judge, never by a node.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "servotree/sim_servo/recording_to_demo.hpp"
#include "servotree/bt/factory.hpp"
#include "servotree/nodes/register.hpp"
#include "servotree/nodes/task_context.hpp"
#include "servotree/servo/demo_set.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/sim/recorder.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/world.hpp"
#include "sim_test_util.hpp"

namespace servotree::nodes::test {

inline const sim::SceneSpec& shapeSorting() {
  static const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  return scene;
}

/// The expert's demonstrations of the shape-sorting scene, recorded once per test program.
inline sim_servo::ExpertDemos& expertDemos() {
  static sim_servo::ExpertDemos demos(shapeSorting());
  return demos;
}

/// The expert's demonstration of `block` in scene seed `seed`, named "<block>_<seed>".
inline const servo::Demonstration& recordedDemo(const std::string& block, std::uint64_t seed = 0) {
  return expertDemos().demo(block, seed);
}

inline servo::DemoSet recordedPool(const std::vector<std::string>& blocks, std::uint64_t seed = 0) {
  return expertDemos().pool(blocks, seed);
}

/// A demo with blank 256x256 images and the given parts, one frame each: enough for the nodes'
/// configuration checks, which run before anything is observed or moved.
inline servo::Demonstration blankDemo(const std::string& name, const std::string& object,
                                      const std::vector<std::string>& parts) {
  servo::Demonstration d;
  d.name = name;
  d.task = "shape_sorting";
  d.target_object = object;
  d.intrinsics.width = d.intrinsics.height = 256;
  d.intrinsics.fx = d.intrinsics.fy = 246;
  d.intrinsics.cx = d.intrinsics.cy = 128;
  for (const std::string& part : parts) {
    servo::DemoFrame f;
    f.part = part;
    f.rgb = cv::Mat(256, 256, CV_8UC3, cv::Scalar(120, 110, 100));
    f.depth_m = cv::Mat(256, 256, CV_32FC1, cv::Scalar(0.3));
    f.mask = cv::Mat(256, 256, CV_8UC1, cv::Scalar(0));
    d.frames.push_back(f);
  }
  return d;
}

/// A world, a robot in it and a context over them, with the task nodes registered; the events
/// the nodes report are collected.
struct Rig {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SimRobot> robot;
  TaskContextPtr context = std::make_shared<TaskContext>();
  std::unique_ptr<bt::BehaviorTreeFactory> factory = std::make_unique<bt::BehaviorTreeFactory>();
  std::vector<StepEvent> events;

  explicit Rig(servo::DemoSet pool, std::uint64_t scene_seed = 0, bool render = true,
               const std::function<void(sim::SimRobotOptions&)>& configure = {}) {
    world = std::make_unique<sim::World>(shapeSorting(), scene_seed);
    sim::SimRobotOptions options;
    options.render = render;
    if (configure) configure(options);
    robot = std::make_unique<sim::SimRobot>(*world, options);
    context->robot = robot.get();
    context->pool = std::move(pool);
    context->flow = servo::makeOpticalFlow("dis");
    context->seed = scene_seed;
    context->report = [this](const StepEvent& e) { events.push_back(e); };
    registerTaskNodes(*factory, context);
  }
  ~Rig() { context->report = nullptr; }

  /// The events of one kind, in order.
  std::vector<StepEvent> eventsOf(const std::string& kind) const {
    std::vector<StepEvent> out;
    for (const StepEvent& e : events)
      if (e.kind == kind) out.push_back(e);
    return out;
  }

  /// Puts a block where the home view does not see it (on the table, behind the box).
  void putOutOfView(const std::string& block, double y_m) {
    const int b = shapeSorting().blockIndex(block);
    Eigen::Isometry3d T = world->blockPose(b);
    T.translation().x() = 0.95;
    T.translation().y() = y_m;
    world->placeBlock(b, T);
  }

  /// Shifts a block on the table by (dx, dy) and turns it by dyaw about its vertical axis, so
  /// that it is not quite where its demo saw it.
  void moveBlock(const std::string& block, double dx_m, double dy_m, double dyaw_rad) {
    const int b = shapeSorting().blockIndex(block);
    const Eigen::Isometry3d T = world->blockPose(b);
    const Eigen::Vector3d c = T.translation();
    const Eigen::Isometry3d motion = Eigen::Translation3d(dx_m, dy_m, 0) * Eigen::Translation3d(c) *
                                     Eigen::AngleAxisd(dyaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(-c);
    world->placeBlock(b, motion * T);
  }

  /// Wrist-camera pixels showing `block` now (ground truth, for checking a scene set-up).
  int pixelsOf(const std::string& block) {
    const sim::RenderedImages images = robot->renderWrist();
    return cv::countNonZero(images.mask == sim::kFirstBlockId + shapeSorting().blockIndex(block));
  }
};

/// "<root>...<BehaviorTree ID="T">body</BehaviorTree></root>".
inline std::string treeXml(const std::string& body) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\">" + body + "</BehaviorTree></root>";
}

}  // namespace servotree::nodes::test
