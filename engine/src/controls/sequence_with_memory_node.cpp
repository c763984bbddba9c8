// SequenceWithMemory, as BehaviorTree.CPP v4's.
#include "servotree/bt/controls/sequence_with_memory_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus SequenceWithMemory::tick() {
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
      case NodeStatus::FAILURE:
        // Keep current_child_: the next run starts again at the child that failed.
        for (std::size_t i = current_child_; i < children_count; ++i) haltChild(i);
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
        ++current_child_;
        // Give control back between children that finished within one tick, so that the
        // sequence can be interrupted; the wake-up makes the tree tick again at once.
        if (requiresWakeUp() && previous == NodeStatus::IDLE && current_child_ < children_count) {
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

}  // namespace servotree::bt
