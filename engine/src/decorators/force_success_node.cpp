// ForceSuccess, as BehaviorTree.CPP v4's ForceSuccessNode.
#include "servotree/bt/decorators/force_success_node.hpp"

namespace servotree::bt {

NodeStatus ForceSuccessNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (isStatusCompleted(child_status)) {
    resetChild();
    return NodeStatus::SUCCESS;
  }
  return child_status;
}

}  // namespace servotree::bt
