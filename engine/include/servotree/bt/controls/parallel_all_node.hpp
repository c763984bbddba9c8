// ParallelAll: ticks all its children on every tick until every one of them has finished
// (none is halted early); FAILURE if at least `max_failures` of them failed, else SUCCESS.
// A negative max_failures is taken from the number of children (-1 means all).
#pragma once

#include <optional>
#include <vector>

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

class ParallelAllNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  static PortsList providedPorts() {
    return {InputPort<int>("max_failures", 1,
                           "If the number of children returning FAILURE exceeds this value, ParallelAll returns FAILURE")};
  }

  /// max_failures as a count of children (a negative port value resolved).
  std::size_t failureThreshold() const { return failure_threshold_; }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  void clear();

  std::size_t failure_threshold_ = 1;
  std::optional<int> max_failures_literal_;
  std::vector<bool> completed_;
  std::size_t completed_count_ = 0;
  std::size_t failure_count_ = 0;
};

}  // namespace servotree::bt
