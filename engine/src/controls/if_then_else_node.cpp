// IfThenElse, as BehaviorTree.CPP v4's IfThenElseNode.
#include "servotree/bt/controls/if_then_else_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus IfThenElseNode::tick() {
  const std::size_t children_count = children_.size();
  if (children_count != 2 && children_count != 3)
    throw LogicError(describe() + ": IfThenElse must have 2 or 3 children, it has " + std::to_string(children_count));
  setStatus(NodeStatus::RUNNING);

  if (child_index_ == 0) {
    TreeNode* condition = children_[0];
    switch (condition->executeTick()) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        child_index_ = 1;
        break;
      case NodeStatus::FAILURE:
        if (children_count == 2) return NodeStatus::FAILURE;
        child_index_ = 2;
        break;
      case NodeStatus::SKIPPED:
        // BehaviorTree.CPP has no branch for a skipped condition and throws too.
        throw LogicError(describe() + ": the condition (first child) was skipped; IfThenElse needs SUCCESS or FAILURE");
      case NodeStatus::IDLE:
        throwChildReturnedIdle(*this, *condition);
    }
  }

  const NodeStatus status = children_[child_index_]->executeTick();
  if (status == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  resetChildren();
  child_index_ = 0;
  return status;
}

void IfThenElseNode::halt() {
  child_index_ = 0;
  ControlNode::halt();
}

}  // namespace servotree::bt
