// UnsetBlackboard: removes the entry `key` from the blackboard; SUCCESS even if it was absent.
#pragma once

#include "servotree/bt/action_node.hpp"

namespace servotree::bt {

class UnsetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

  static PortsList providedPorts() { return {InputPort<std::string>("key", "Key of the entry to remove")}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
