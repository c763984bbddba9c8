// ReactiveFallback: ticks every child from the first on each tick, so that a higher-priority
// child that starts to succeed interrupts (halts) the RUNNING one after it.
#pragma once

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

/// SUCCESS (all children reset) as soon as a child succeeds; RUNNING when a child runs (every
/// other child is halted); FAILURE when all failed (SKIPPED if all were skipped).
class ReactiveFallback : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace servotree::bt
