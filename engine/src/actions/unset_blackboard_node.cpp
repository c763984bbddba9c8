// UnsetBlackboard, as BehaviorTree.CPP v4's UnsetBlackboardNode.
#include "servotree/bt/actions/unset_blackboard_node.hpp"

namespace servotree::bt {

NodeStatus UnsetBlackboardNode::tick() {
  config().blackboard->unset(getInputOrThrow<std::string>("key"));
  return NodeStatus::SUCCESS;
}

}  // namespace servotree::bt
