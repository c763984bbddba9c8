// Sequence / Fallback (and their Async forms), as BehaviorTree.CPP v4's SequenceNode and
// FallbackNode, which differ only in which child result is decisive.
#include "servotree/bt/controls/ordered_control_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus OrderedControlNode::tick() {
  const std::size_t children_count = children_.size();
  // Skips are counted over one run of the node, which starts when it is not active.
  if (!isStatusActive(status())) skipped_count_ = 0;
  setStatus(NodeStatus::RUNNING);

  while (current_child_ < children_count) {
    TreeNode* child = children_[current_child_];
    const NodeStatus previous = child->status();
    const NodeStatus child_status = child->executeTick();
    if (child_status == NodeStatus::RUNNING) return NodeStatus::RUNNING;
    if (child_status == decisive_) {
      resetChildren();
      current_child_ = 0;
      return decisive_;
    }
    if (child_status == NodeStatus::SKIPPED) {
      ++current_child_;
      ++skipped_count_;
      continue;
    }
    if (child_status == NodeStatus::IDLE) throwChildReturnedIdle(*this, *child);
    ++current_child_;
    // The Async forms give control back after a child that finished within one tick, so that
    // a long synchronous run of children can be interrupted.
    if (asynchronous_ && requiresWakeUp() && previous == NodeStatus::IDLE && current_child_ < children_count) {
      emitWakeUpSignal();
      return NodeStatus::RUNNING;
    }
  }

  const bool all_skipped = skipped_count_ == children_count;
  resetChildren();
  current_child_ = 0;
  skipped_count_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : exhausted_;
}

void OrderedControlNode::halt() {
  current_child_ = 0;
  skipped_count_ = 0;
  ControlNode::halt();
}

}  // namespace servotree::bt
