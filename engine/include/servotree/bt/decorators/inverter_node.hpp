// Inverter: SUCCESS becomes FAILURE and FAILURE becomes SUCCESS; RUNNING and SKIPPED pass.
#pragma once

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class InverterNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
