// Precondition, as BehaviorTree.CPP v4's PreconditionNode, except that halt() forgets that the
// child was running: BehaviorTree.CPP keeps the flag, so after a halt its next run skips the
// `if` check.
#include "servotree/bt/decorators/precondition_node.hpp"

#include "node_helpers.hpp"
#include "port_cache.hpp"

namespace servotree::bt {

PreconditionNode::PreconditionNode(std::string name, NodeConfig config)
    : DecoratorNode(std::move(name), std::move(config)), script_(std::make_unique<PortScript>("if")) {
  script_->loadIfLiteral(*this);
}

PreconditionNode::~PreconditionNode() = default;

NodeStatus PreconditionNode::tick() {
  const ScriptFunction& condition = script_->load(*this);
  const NodeStatus else_status = readCachedInput<NodeStatus>(*this, "else", else_literal_).value();

  if (!child_running_) {
    if (!runNodeScript(*this, condition).cast<bool>()) return else_status;
    child_running_ = true;
  }

  const NodeStatus child_status = child_->executeTick();
  if (isStatusCompleted(child_status)) {
    resetChild();
    child_running_ = false;
  }
  return child_status;
}

void PreconditionNode::halt() {
  child_running_ = false;
  DecoratorNode::halt();
}

}  // namespace servotree::bt
