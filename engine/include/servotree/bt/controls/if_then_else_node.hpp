// IfThenElse: ticks the first child (the condition); on SUCCESS runs the second, on FAILURE
// the third (or returns FAILURE if there are only two). The condition is not re-checked
// while the chosen branch is RUNNING (see WhileDoElse for that).
#pragma once

#include <utility>

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  /// The condition, the "then" branch and an optional "else" branch.
  static constexpr std::pair<int, int> childrenRange() { return {2, 3}; }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t child_index_ = 0;  // 0: the condition is next; 1 or 2: the running branch
};

}  // namespace servotree::bt
