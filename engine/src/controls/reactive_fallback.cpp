// ReactiveFallback, as BehaviorTree.CPP v4's.
#include "servotree/bt/controls/reactive_fallback.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus ReactiveFallback::tick() {
  bool all_skipped = true;
  setStatus(NodeStatus::RUNNING);

  for (std::size_t index = 0; index < children_.size(); ++index) {
    TreeNode* child = children_[index];
    const NodeStatus child_status = child->executeTick();
    all_skipped &= child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::RUNNING:
        for (std::size_t i = 0; i < children_.size(); ++i) {
          if (i != index) haltChild(i);
        }
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        break;
      case NodeStatus::SUCCESS:
        resetChildren();
        return NodeStatus::SUCCESS;
      case NodeStatus::SKIPPED:
        haltChild(index);
        break;
      case NodeStatus::IDLE:
        throwChildReturnedIdle(*this, *child);
    }
  }

  resetChildren();
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

}  // namespace servotree::bt
