#include "servotree/nodes/go_home.hpp"

namespace servotree::nodes {

bt::PortsList GoHome::providedPorts() {
  return {bt::InputPort<double>("speed_mps", 0.20, "cap on the TCP speed on the way"), reasonPort()};
}

bt::NodeStatus GoHome::onStart() {
  const TaskContext& ctx = context();
  if (ctx.pool.empty()) invalid("the task context's demonstration pool is empty, so there is no home pose");
  const double speed_mps = input<double>("speed_mps");
  if (!(speed_mps > 0.0)) invalid("speed_mps must be positive, got " + std::to_string(speed_mps));
  robot::TcpTarget target = robot::TcpTarget::fullPose(ctx.pool[0].first().T_base_tcp);
  target.max_speed_mps = speed_mps;
  const robot::CommandResult c = arm().commandTcp(target);
  if (!c) return fail("home pose refused: " + c.error);
  ticks_ = 0;
  return onRunning();
}

bt::NodeStatus GoHome::onRunning() {
  const robot::MotionReport report = arm().advance();
  ++ticks_;
  switch (report.state) {
    case robot::MotionState::kReached:
      emitStep("home", "at the home pose (" + std::to_string(ticks_) + " steps)", JsonObject().add("steps", ticks_));
      return bt::NodeStatus::SUCCESS;
    case robot::MotionState::kBlocked:
    case robot::MotionState::kFault:
      arm().halt();
      return fail(std::string("on the way home: robot ") + robot::toString(report.state) + ": " + report.message);
    case robot::MotionState::kIdle: return fail("on the way home: the robot dropped the motion (idle)");
    case robot::MotionState::kMoving: break;
  }
  if (ticks_ >= context().max_ticks_per_node) {
    arm().halt();
    return fail("on the way home: timeout after " + std::to_string(ticks_) + " control steps");
  }
  return bt::NodeStatus::RUNNING;
}

void GoHome::onHalted() { arm().halt(); }

}  // namespace servotree::nodes
