#include "servotree/nodes/grasp.hpp"

#include <algorithm>

namespace servotree::nodes {

bt::PortsList Grasp::providedPorts() {
  return {bt::OutputPort<double>("width_m", "{gripper_width_m}", "measured finger opening when the fingers settled"),
          reasonPort()};
}

bt::NodeStatus Grasp::onStart() {
  widths_m_.clear();
  periods_ = 0;
  arm().commandGripper(robot::GripperCommand::kClose);
  return step();
}

bt::NodeStatus Grasp::onRunning() { return step(); }

void Grasp::onHalted() {
  // Only the fingers were commanded; they keep their grip rather than drop what they may hold.
  widths_m_.clear();
}

bt::NodeStatus Grasp::step() {
  robot::Robot& robot = arm();
  const TaskContext& ctx = context();
  const double width_m = robot.observe().gripper_width_m;
  widths_m_.push_back(width_m);
  const std::size_t window = static_cast<std::size_t>(std::max(1, ctx.sequence.gripper_settle_ticks)) + 1;
  const bool waited = periods_ * robot.controlPeriod() >= kMinWait_s - 1e-9;
  bool settled = false;
  if (widths_m_.size() >= window) {
    const auto [lo, hi] = std::minmax_element(widths_m_.end() - window, widths_m_.end());
    settled = *hi - *lo < ctx.sequence.gripper_settled_m;
  }
  const std::string width_text = formatShort(width_m * 1000.0) + " mm";
  if (waited && settled) {
    output("width_m", width_m);
    if (ctx.holding(width_m)) {
      emitStep("grasp", "holding (width " + width_text + ")", JsonObject().add("width_m", width_m).add("holding", true));
      return bt::NodeStatus::SUCCESS;
    }
    if (width_m >= ctx.held.max_m) return fail("the fingers did not close (width " + width_text + ")");
    return fail("closed on nothing (width " + width_text + ")");
  }
  if (periods_ >= ctx.sequence.gripper_timeout_ticks)
    return fail("the fingers did not settle within " + std::to_string(periods_) + " control periods (width " +
                width_text + ")");
  const robot::MotionReport report = robot.advance();
  ++periods_;
  if (report.state == robot::MotionState::kFault)
    return fail(std::string("robot fault while closing: ") + report.message);
  return bt::NodeStatus::RUNNING;
}

}  // namespace servotree::nodes
