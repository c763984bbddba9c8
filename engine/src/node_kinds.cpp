// The behaviour the node kinds add to TreeNode: synchronous checks, the stateful action cycle,
// and how control nodes and decorators halt their children.
#include "servotree/bt/action_node.hpp"
#include "servotree/bt/control_node.hpp"
#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {
void detail::throwNotFinished(const TreeNode& node, NodeStatus status, const char* kind) {
  throw LogicError(node.describe() + ": a " + kind + " must return SUCCESS or FAILURE, not " +
                   std::string(toString(status)));
}

NodeStatus StatefulActionNode::tick() {
  const NodeStatus previous = status();
  if (previous == NodeStatus::IDLE) {
    halt_requested_ = false;
    const NodeStatus started = onStart();
    if (started == NodeStatus::IDLE) throw LogicError(describe() + ": onStart() must not return IDLE");
    return started;
  }
  if (previous == NodeStatus::RUNNING) {
    const NodeStatus running = onRunning();
    if (running == NodeStatus::IDLE) throw LogicError(describe() + ": onRunning() must not return IDLE");
    return running;
  }
  return previous;
}

void StatefulActionNode::halt() {
  halt_requested_ = true;
  if (status() == NodeStatus::RUNNING) onHalted();
  resetStatus();
}

void ControlNode::halt() {
  resetChildren();
  resetStatus();
}

void ControlNode::haltChild(std::size_t index) {
  TreeNode* child = children_.at(index);
  if (child->status() == NodeStatus::RUNNING) child->haltNode();
  child->resetStatus();
}

void ControlNode::resetChildren() {
  for (TreeNode* child : children_) {
    if (child->status() == NodeStatus::RUNNING) child->haltNode();
    child->resetStatus();
  }
}

NodeStatus DecoratorNode::executeTick() {
  const NodeStatus status = TreeNode::executeTick();
  if (child_ && isStatusCompleted(child_->status())) child_->resetStatus();
  return status;
}

void DecoratorNode::halt() {
  resetChild();
  resetStatus();
}

void DecoratorNode::resetChild() {
  if (!child_) return;
  if (child_->status() == NodeStatus::RUNNING) child_->haltNode();
  child_->resetStatus();
}

}  // namespace servotree::bt
