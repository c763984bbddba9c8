#include "servotree/nodes/is_holding.hpp"

namespace servotree::nodes {

bt::PortsList IsHolding::providedPorts() {
  return {bt::OutputPort<double>("width_m", "{gripper_width_m}", "the measured finger opening"), reasonPort()};
}

bt::NodeStatus IsHolding::tick() {
  const TaskContext& ctx = context();
  const double width_m = arm().observe().gripper_width_m;
  output("width_m", width_m);
  const bool holding = ctx.holding(width_m);
  const bool changed = last_answer_ != holding;
  last_answer_ = holding;
  const std::string width = "width " + formatShort(width_m * 1000.0) + " mm";
  if (holding) {
    if (changed) emitStep("check", "holding (" + width + ")", JsonObject().add("width_m", width_m).add("holding", true));
    return bt::NodeStatus::SUCCESS;
  }
  const std::string why = width_m >= ctx.held.max_m ? "the gripper is open" : "the fingers are closed on nothing";
  return fail("not holding: " + why + " (" + width + ", held between " + formatShort(ctx.held.min_m * 1000.0) +
                  " and " + formatShort(ctx.held.max_m * 1000.0) + " mm)",
              changed);
}

}  // namespace servotree::nodes
