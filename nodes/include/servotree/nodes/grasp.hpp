// Grasp: closes the fingers and judges from the measured width alone whether they hold
// something, as on a real gripper. See docs/nodes.md.
#pragma once

#include <vector>

#include "servotree/nodes/task_node.hpp"

namespace servotree::nodes {

/// Commands close, then one control period per tick until the measured width has settled
/// (changed less than SequenceParams::gripper_settled_m over gripper_settle_ticks periods, and at
/// least kMinWait_s after the command). SUCCESS when TaskContext::holding(width); FAILURE
/// "closed on nothing (width X mm)" otherwise. Closing fingers that are already closed changes
/// nothing, so after a grasp part that ended with a close it just checks.
class Grasp : public TaskNode<bt::StatefulActionNode> {
 public:
  using TaskNode::TaskNode;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription = "Closes the gripper and checks from its width that it holds something.";
  static constexpr double kMinWait_s = 0.25;

 protected:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

 private:
  bt::NodeStatus step();
  std::vector<double> widths_m_;
  int periods_ = 0;
};

}  // namespace servotree::nodes
