// SequenceWithMemory: a Sequence that does not start again from the first child after a
// failure: the next run resumes at the child that failed (already succeeded ones are not
// repeated). Between synchronous children it returns RUNNING and asks to be woken up.
#pragma once

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

class SequenceWithMemory : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  // halt() keeps the current child, as BehaviorTree.CPP does: halting is not a failure
  // of the children that already succeeded.

 private:
  std::size_t current_child_ = 0;
  std::size_t skipped_count_ = 0;
};

}  // namespace servotree::bt
