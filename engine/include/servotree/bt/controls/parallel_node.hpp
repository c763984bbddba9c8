// Parallel: ticks all its children on every tick (in one thread, one after the other) until
// `success_count` of them succeeded or `failure_count` failed; then halts the others.
// Negative counts are taken from the number of children, as Python indexes: -1 means all.
#pragma once

#include <optional>
#include <vector>

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

class ParallelNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  static PortsList providedPorts() {
    return {InputPort<int>("success_count", -1, "number of children that need to succeed to trigger a SUCCESS"),
            InputPort<int>("failure_count", 1, "number of children that need to fail to trigger a FAILURE")};
  }

  /// The thresholds as counts of children (negative port values resolved).
  std::size_t successThreshold() const;
  std::size_t failureThreshold() const;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  void clear();

  int success_threshold_ = -1;
  int failure_threshold_ = 1;
  std::optional<int> success_literal_;
  std::optional<int> failure_literal_;
  std::vector<bool> completed_;  // children that finished in this run; not ticked again
  std::size_t success_count_ = 0;
  std::size_t failure_count_ = 0;
};

}  // namespace servotree::bt
