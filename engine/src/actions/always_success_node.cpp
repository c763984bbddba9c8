// AlwaysSuccess, as BehaviorTree.CPP v4's AlwaysSuccessNode.
#include "servotree/bt/actions/always_success_node.hpp"

namespace servotree::bt {

NodeStatus AlwaysSuccessNode::tick() { return NodeStatus::SUCCESS; }

}  // namespace servotree::bt
