// ReactiveSequence / ReactiveFallback, as BehaviorTree.CPP v4's.
#include "servotree/bt/controls/reactive_control_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus ReactiveControlNode::tick() {
  bool all_skipped = true;
  setStatus(NodeStatus::RUNNING);

  for (std::size_t index = 0; index < children_.size(); ++index) {
    TreeNode* child = children_[index];
    const NodeStatus child_status = child->executeTick();
    all_skipped &= child_status == NodeStatus::SKIPPED;
    if (child_status == NodeStatus::RUNNING) {
      // Only one child may be running: the others (a later one that ran before an earlier
      // one started running again) are halted, and all are IDLE the next time we tick them.
      for (std::size_t i = 0; i < children_.size(); ++i) {
        if (i != index) haltChild(i);
      }
      return NodeStatus::RUNNING;
    }
    if (child_status == decisive_) {
      resetChildren();
      return decisive_;
    }
    if (child_status == NodeStatus::SKIPPED) haltChild(index);  // so it can be skipped (or run) again
    else if (child_status == NodeStatus::IDLE) throwChildReturnedIdle(*this, *child);
  }

  resetChildren();
  return all_skipped ? NodeStatus::SKIPPED : exhausted_;
}

}  // namespace servotree::bt
