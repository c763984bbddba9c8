// RunOnce: ticks the child until it finishes once. Afterwards the node is SKIPPED
// (then_skip="true", the default) or keeps returning the status the child finished with.
#pragma once

#include <optional>

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class RunOnceNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList providedPorts() {
    return {InputPort<bool>("then_skip", true,
                            "If true, skip after the first execution, otherwise return the same NodeStatus "
                            "returned once by the child.")};
  }

 protected:
  NodeStatus tick() override;

 private:
  bool already_ticked_ = false;
  NodeStatus returned_status_ = NodeStatus::IDLE;
  std::optional<bool> then_skip_literal_;
};

}  // namespace servotree::bt
