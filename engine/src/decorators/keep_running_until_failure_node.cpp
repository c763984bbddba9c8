// KeepRunningUntilFailure, as BehaviorTree.CPP v4's KeepRunningUntilFailureNode.
#include "servotree/bt/decorators/keep_running_until_failure_node.hpp"

namespace servotree::bt {

NodeStatus KeepRunningUntilFailureNode::tick() {
  setStatus(NodeStatus::RUNNING);
  switch (child_->executeTick()) {
    case NodeStatus::FAILURE:
      resetChild();
      return NodeStatus::FAILURE;
    case NodeStatus::SUCCESS:
      resetChild();
      return NodeStatus::RUNNING;
    default:
      // RUNNING, and also a SKIPPED child: BehaviorTree.CPP returns its own status, RUNNING.
      return NodeStatus::RUNNING;
  }
}

}  // namespace servotree::bt
