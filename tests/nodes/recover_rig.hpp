// The world, robot and context Recover's tests and benchmark run in: a shape-sorting world at a
// scene seed, Recover registered on a factory of its own, and the ground-truth helpers that set a
// scene up (place a block, move the TCP) and judge it (a block's pixels, a demo's score now).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "nodes_test_util.hpp"
#include "servotree/nodes/recover.hpp"
#include "servotree/robot/pose.hpp"
#include "servotree/servo/ranking.hpp"

namespace servotree::nodes::test {

struct RecoverRig {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SimRobot> robot;
  TaskContextPtr context = std::make_shared<TaskContext>();
  bt::BehaviorTreeFactory factory;
  std::vector<StepEvent> events;

  explicit RecoverRig(std::uint64_t scene_seed, servo::DemoSet pool = recordedPool({"square"}),
                      const sim::SimRobotOptions& options = {}) {
    world = std::make_unique<sim::World>(shapeSorting(), scene_seed);
    robot = std::make_unique<sim::SimRobot>(*world, options);
    context->robot = robot.get();
    context->pool = std::move(pool);
    context->flow = servo::makeOpticalFlow("dis");
    context->seed = scene_seed;
    context->report = [this](const StepEvent& e) { events.push_back(e); };
    registerRecover(factory, context);
  }
  ~RecoverRig() { context->report = nullptr; }

  int block(const std::string& name) const { return shapeSorting().blockIndex(name); }
  void placeBlock(const std::string& name, double x_m, double y_m, double yaw_rad = 0.0) {
    Eigen::Isometry3d T = world->blockPose(block(name));
    T.translation().head<2>() = Eigen::Vector2d(x_m, y_m);
    T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    world->placeBlock(block(name), T);
    world->stepFor(0.2);
  }
  /// Stands block `top` on block `bottom`, centred, and lets it settle.
  void stackOn(const std::string& top, const std::string& bottom) {
    Eigen::Isometry3d T = world->blockPose(block(bottom));
    T.translation().z() += world->scene().blocks[block(bottom)].height_m / 2 +
                           world->scene().blocks[block(top)].height_m / 2 + 0.001;
    world->placeBlock(block(top), T);
    world->stepFor(0.5);
  }
  /// The wrist camera's mask of the block now (ground truth).
  cv::Mat maskOf(const std::string& name) {
    const sim::RenderedImages images = robot->renderWrist();
    return images.mask == sim::kFirstBlockId + block(name);
  }
  int pixelsOf(const std::string& name) { return cv::countNonZero(maskOf(name)); }
  bool moveTcp(const Eigen::Isometry3d& T) {
    if (!robot->commandTcp(robot::TcpTarget::fullPose(T))) return false;
    for (int i = 0; i < 300; ++i) {
      const robot::MotionReport r = robot->advance();
      if (r.state == robot::MotionState::kReached) return true;
      if (r.state == robot::MotionState::kFault || r.state == robot::MotionState::kBlocked) return false;
    }
    return false;
  }
  bool moveTcp(const Eigen::Vector3d& p_m) { return moveTcp(robot::gripperDownPose(p_m, 0.0)); }
  /// Ticks the tree to the end, one control period per tick.
  bt::NodeStatus run(bt::Tree& tree) {
    bt::NodeStatus status = bt::NodeStatus::RUNNING;
    for (int i = 0; i < 3000 && status == bt::NodeStatus::RUNNING; ++i) status = tree.tickOnce();
    return status;
  }
  std::string messages() const {
    std::string out;
    for (const StepEvent& e : events) out += "  " + e.kind + ": " + e.message + "\n";
    return out;
  }
  /// The score of `demo` against the view now (the context's default distance, reprojection).
  double scoreNow(const std::string& demo) {
    servo::SelectionParams params;
    params.filter.part = "grasp";
    params.filter.names = {demo};
    params.keep_diagnostics = false;
    return servo::rankDemonstrations(robot->observe(), context->pool, *context->flow, params)
        .candidates.front()
        .score;
  }
};

}  // namespace servotree::nodes::test
