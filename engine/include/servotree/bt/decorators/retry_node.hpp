// RetryUntilSuccessful: ticks a failing child again, up to `num_attempts` times in all (-1:
// forever); SUCCESS as soon as it succeeds. Between synchronous attempts it returns RUNNING
// and asks to be woken up, so that Tree::tickOnce() runs the next attempt at once.
#pragma once

#include <optional>

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class RetryNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList providedPorts() {
    return {InputPort<int>("num_attempts",
                           "Execute again a failing child up to N times. Use -1 to create an infinite loop.")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  int max_attempts_ = 0;
  int try_count_ = 0;
  std::optional<int> num_attempts_literal_;
};

}  // namespace servotree::bt
