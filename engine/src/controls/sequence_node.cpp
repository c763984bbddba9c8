// Sequence / AsyncSequence, as BehaviorTree.CPP v4's SequenceNode.
#include "servotree/bt/controls/sequence_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus SequenceNode::tick() {
  const std::size_t children_count = children_.size();
  // Skips are counted over one run of the sequence, which starts when it is not active.
  if (!isStatusActive(status())) skipped_count_ = 0;
  setStatus(NodeStatus::RUNNING);

  while (current_child_ < children_count) {
    TreeNode* child = children_[current_child_];
    const NodeStatus previous = child->status();
    const NodeStatus child_status = child->executeTick();
    switch (child_status) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        resetChildren();
        current_child_ = 0;
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
        ++current_child_;
        // AsyncSequence gives control back after a child that finished within one tick, so
        // that a long synchronous sequence can be interrupted.
        if (asynchronous_ && requiresWakeUp() && previous == NodeStatus::IDLE && current_child_ < children_count) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::SKIPPED:
        ++current_child_;
        ++skipped_count_;
        break;
      case NodeStatus::IDLE:
        throwChildReturnedIdle(*this, *child);
    }
  }

  const bool all_skipped = skipped_count_ == children_count;
  resetChildren();
  current_child_ = 0;
  skipped_count_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

void SequenceNode::halt() {
  current_child_ = 0;
  skipped_count_ = 0;
  ControlNode::halt();
}

}  // namespace servotree::bt
