// IsHolding: does the gripper hold something? Judged from the measured finger width alone, as
// on a real gripper. See docs/nodes.md.
#pragma once

#include <optional>

#include "servotree/nodes/task_node.hpp"

namespace servotree::nodes {

/// SUCCESS when TaskContext::holding(observed width): the fingers are closed on something
/// (an open gripper reads its full opening, above held.max_m; fingers closed on nothing read
/// below held.min_m). Reports a "check" step when its answer changes, so a reactive tree that
/// asks every tick does not flood the trace.
class IsHolding : public TaskNode<bt::ConditionNode> {
 public:
  using TaskNode::TaskNode;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription = "SUCCESS when the measured gripper width says the fingers hold something.";

 protected:
  bt::NodeStatus tick() override;

 private:
  std::optional<bool> last_answer_;
};

}  // namespace servotree::nodes
