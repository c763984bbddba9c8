// Fallback / AsyncFallback, as BehaviorTree.CPP v4's FallbackNode.
#include "servotree/bt/controls/fallback_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus FallbackNode::tick() {
  const std::size_t children_count = children_.size();
  if (!isStatusActive(status())) skipped_count_ = 0;
  setStatus(NodeStatus::RUNNING);

  while (current_child_ < children_count) {
    TreeNode* child = children_[current_child_];
    const NodeStatus previous = child->status();
    const NodeStatus child_status = child->executeTick();
    switch (child_status) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        resetChildren();
        current_child_ = 0;
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
        ++current_child_;
        // AsyncFallback: see AsyncSequence.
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
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

void FallbackNode::halt() {
  current_child_ = 0;
  skipped_count_ = 0;
  ControlNode::halt();
}

}  // namespace servotree::bt
