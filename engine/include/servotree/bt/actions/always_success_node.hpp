// AlwaysSuccess: an action that does nothing and returns SUCCESS.
#pragma once

#include "servotree/bt/action_node.hpp"

namespace servotree::bt {

class AlwaysSuccessNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
