// RunOnce, as BehaviorTree.CPP v4's RunOnceNode.
#include "servotree/bt/decorators/run_once_node.hpp"

#include "port_cache.hpp"

namespace servotree::bt {

NodeStatus RunOnceNode::tick() {
  // As in BehaviorTree.CPP, an unreadable then_skip means the default (true).
  const bool skip = readCachedInput<bool>(*this, "then_skip", then_skip_literal_).value_or(true);
  if (already_ticked_) return skip ? NodeStatus::SKIPPED : returned_status_;

  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (isStatusCompleted(child_status)) {
    already_ticked_ = true;
    returned_status_ = child_status;
    resetChild();
  }
  return child_status;
}

}  // namespace servotree::bt
