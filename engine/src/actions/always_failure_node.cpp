// AlwaysFailure, as BehaviorTree.CPP v4's AlwaysFailureNode.
#include "servotree/bt/actions/always_failure_node.hpp"

namespace servotree::bt {

NodeStatus AlwaysFailureNode::tick() { return NodeStatus::FAILURE; }

}  // namespace servotree::bt
