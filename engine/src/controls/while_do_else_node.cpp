// WhileDoElse, as BehaviorTree.CPP v4's WhileDoElseNode.
#include "servotree/bt/controls/while_do_else_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus WhileDoElseNode::tick() {
  const std::size_t children_count = children_.size();
  if (children_count != 2 && children_count != 3)
    throw LogicError(describe() + ": WhileDoElse must have 2 or 3 children, it has " + std::to_string(children_count));
  setStatus(NodeStatus::RUNNING);

  TreeNode* condition = children_[0];
  NodeStatus status = NodeStatus::IDLE;
  switch (condition->executeTick()) {
    case NodeStatus::RUNNING:
      return NodeStatus::RUNNING;
    case NodeStatus::SUCCESS:
      if (children_count == 3) haltChild(2);
      status = children_[1]->executeTick();
      break;
    case NodeStatus::FAILURE:
      if (children_count == 2) {
        status = NodeStatus::FAILURE;
      } else {
        haltChild(1);
        status = children_[2]->executeTick();
      }
      break;
    case NodeStatus::SKIPPED:
      // BehaviorTree.CPP would return IDLE here, which its parent rejects; say why instead.
      throw LogicError(describe() + ": the condition (first child) was skipped; WhileDoElse needs SUCCESS or FAILURE");
    case NodeStatus::IDLE:
      throwChildReturnedIdle(*this, *condition);
  }

  if (status == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  resetChildren();
  return status;
}

}  // namespace servotree::bt
