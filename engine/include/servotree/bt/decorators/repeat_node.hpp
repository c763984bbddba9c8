// Repeat: ticks a successful child up to `num_cycles` times (-1: forever); FAILURE as soon as
// the child fails. Between synchronous cycles it returns RUNNING and asks to be woken up, so
// that Tree::tickOnce() runs the next cycle at once and the loop stays interruptible.
#pragma once

#include <optional>

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class RepeatNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList providedPorts() {
    return {InputPort<int>("num_cycles", "Repeat a successful child up to N times. Use -1 to create an infinite loop.")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  int num_cycles_ = 0;
  int repeat_count_ = 0;
  std::optional<int> num_cycles_literal_;
};

}  // namespace servotree::bt
