#include "servotree/bt/subtree_node.hpp"

namespace servotree::bt {

NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::IDLE) setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (isStatusCompleted(child_status)) resetChild();
  return child_status;
}

}  // namespace servotree::bt
