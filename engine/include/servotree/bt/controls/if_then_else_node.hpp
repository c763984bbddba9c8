// IfThenElse: ticks the first child (the condition); on SUCCESS runs the second, on FAILURE
// the third (or returns FAILURE if there are only two). The condition is not re-checked
// while the chosen branch is RUNNING (see WhileDoElse for that).
#pragma once

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t child_index_ = 0;  // 0: the condition is next; 1 or 2: the running branch
};

}  // namespace servotree::bt
