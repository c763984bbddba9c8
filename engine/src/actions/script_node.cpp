// Script, as BehaviorTree.CPP v4's ScriptNode.
#include "servotree/bt/actions/script_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

ScriptNode::ScriptNode(std::string name, NodeConfig config)
    : SyncActionNode(std::move(name), std::move(config)), script_(std::make_unique<PortScript>("code")) {
  script_->loadIfLiteral(*this);
}

ScriptNode::~ScriptNode() = default;

NodeStatus ScriptNode::tick() {
  runNodeScript(*this, script_->load(*this));
  return NodeStatus::SUCCESS;
}

}  // namespace servotree::bt
