// KeepRunningUntilFailure: ticks the child again and again; RUNNING while it succeeds (or
// runs), FAILURE when it fails.
#pragma once

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
