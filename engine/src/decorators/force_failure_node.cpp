// ForceFailure, as BehaviorTree.CPP v4's ForceFailureNode.
#include "servotree/bt/decorators/force_failure_node.hpp"

namespace servotree::bt {

NodeStatus ForceFailureNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (isStatusCompleted(child_status)) {
    resetChild();
    return NodeStatus::FAILURE;
  }
  return child_status;
}

}  // namespace servotree::bt
