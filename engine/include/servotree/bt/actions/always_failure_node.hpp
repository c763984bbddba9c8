// AlwaysFailure: an action that does nothing and returns FAILURE.
#pragma once

#include "servotree/bt/action_node.hpp"

namespace servotree::bt {

class AlwaysFailureNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
