// GoHome: moves the TCP to the observation pose every demonstration starts from, so the next
// selection compares like with like. See docs/nodes.md.
#pragma once

#include "servotree/nodes/task_node.hpp"

namespace servotree::nodes {

/// The home pose is frame 0's TCP pose of the pool's first demonstration (demos are recorded
/// from the scene's home pose). One control period per tick; SUCCESS when the robot reports the
/// pose reached; FAILURE (with `reason`) when it refuses the goal, is blocked, faults or
/// TaskContext::max_ticks_per_node ticks pass. The gripper is left as it is. Halting stops the arm.
class GoHome : public TaskNode<bt::StatefulActionNode> {
 public:
  using TaskNode::TaskNode;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription =
      "Moves the TCP to the observation pose the demonstrations start from; leaves the gripper as it is.";

 protected:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

 private:
  int ticks_ = 0;
};

}  // namespace servotree::nodes
