// ReactiveSequence, as BehaviorTree.CPP v4's.
#include "servotree/bt/controls/reactive_sequence.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus ReactiveSequence::tick() {
  bool all_skipped = true;
  setStatus(NodeStatus::RUNNING);

  for (std::size_t index = 0; index < children_.size(); ++index) {
    TreeNode* child = children_[index];
    const NodeStatus child_status = child->executeTick();
    all_skipped &= child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::RUNNING:
        // Only one child may be running: the others (a later one that ran before an earlier
        // one started running again) are halted, and all are IDLE the next time we tick them.
        for (std::size_t i = 0; i < children_.size(); ++i) {
          if (i != index) haltChild(i);
        }
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        resetChildren();
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
        break;
      case NodeStatus::SKIPPED:
        // Reset so that it can be skipped (or run) again next time.
        haltChild(index);
        break;
      case NodeStatus::IDLE:
        throwChildReturnedIdle(*this, *child);
    }
  }

  resetChildren();
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace servotree::bt
