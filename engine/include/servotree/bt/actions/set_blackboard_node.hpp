// SetBlackboard: writes `value` into the blackboard entry named by `output_key`.
//   <SetBlackboard value="42" output_key="answer"/>       stores the text "42" (converted if
//                                                          the entry already has a type)
//   <SetBlackboard value="{src}" output_key="dst"/>       copies the entry src, type and all
#pragma once

#include "servotree/bt/action_node.hpp"

namespace servotree::bt {

class SetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

  static PortsList providedPorts() {
    return {InputPort("value", "Value to be written into the output_key"),
            BidirectionalPort("output_key", "Name of the blackboard entry where the value should be written")};
  }

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
