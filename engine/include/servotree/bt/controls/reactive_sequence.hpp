// ReactiveSequence: ticks every child from the first on each tick, so that conditions before
// a RUNNING action are checked again; a condition that fails halts the running action.
#pragma once

#include "servotree/bt/controls/reactive_control_node.hpp"

namespace servotree::bt {

/// FAILURE (all children reset) as soon as a child fails; RUNNING when a child runs (every
/// other child is halted); SUCCESS when all succeeded (SKIPPED if all were skipped).
class ReactiveSequence : public ReactiveControlNode {
 public:
  ReactiveSequence(std::string name, NodeConfig config)
      : ReactiveControlNode(std::move(name), std::move(config), NodeStatus::FAILURE) {}
};

}  // namespace servotree::bt
