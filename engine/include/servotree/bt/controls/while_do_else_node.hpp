// WhileDoElse: the reactive IfThenElse. The first child (the condition) is ticked on every
// tick; SUCCESS runs the second child, FAILURE the third (or returns FAILURE with two), and
// a change of the condition halts the branch that was running.
#pragma once

#include <utility>

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

class WhileDoElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  /// The condition, the "then" branch and an optional "else" branch.
  static constexpr std::pair<int, int> childrenRange() { return {2, 3}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
