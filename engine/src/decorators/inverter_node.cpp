// Inverter, as BehaviorTree.CPP v4's InverterNode.
#include "servotree/bt/decorators/inverter_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

NodeStatus InverterNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  switch (child_status) {
    case NodeStatus::SUCCESS:
      resetChild();
      return NodeStatus::FAILURE;
    case NodeStatus::FAILURE:
      resetChild();
      return NodeStatus::SUCCESS;
    case NodeStatus::RUNNING:
    case NodeStatus::SKIPPED:
      return child_status;
    case NodeStatus::IDLE:
      break;
  }
  throwChildReturnedIdle(*this, *child_);
}

}  // namespace servotree::bt
