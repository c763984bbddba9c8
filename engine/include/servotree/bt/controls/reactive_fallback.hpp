// ReactiveFallback: ticks every child from the first on each tick, so that a higher-priority
// child that starts to succeed interrupts (halts) the RUNNING one after it.
#pragma once

#include "servotree/bt/controls/reactive_control_node.hpp"

namespace servotree::bt {

/// SUCCESS (all children reset) as soon as a child succeeds; RUNNING when a child runs (every
/// other child is halted); FAILURE when all failed (SKIPPED if all were skipped).
class ReactiveFallback : public ReactiveControlNode {
 public:
  ReactiveFallback(std::string name, NodeConfig config)
      : ReactiveControlNode(std::move(name), std::move(config), NodeStatus::SUCCESS) {}
};

}  // namespace servotree::bt
