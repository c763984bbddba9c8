// ForceFailure: FAILURE whenever the child finishes (SUCCESS or FAILURE); RUNNING and
// SKIPPED pass through.
#pragma once

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class ForceFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
