// Sequence: ticks its children in order while they succeed and fails at the first failure.
// Also AsyncSequence, which returns RUNNING (and asks to be woken up) after each child.
#pragma once

#include "servotree/bt/controls/ordered_control_node.hpp"

namespace servotree::bt {

/// SUCCESS when every child succeeded (SKIPPED if all were skipped); FAILURE as soon as one
/// fails, after halting and resetting every child; RUNNING while the current child runs.
class SequenceNode : public OrderedControlNode {
 public:
  /// `asynchronous`: yield to the tree between children (BehaviorTree.CPP's AsyncSequence).
  SequenceNode(std::string name, NodeConfig config, bool asynchronous = false)
      : OrderedControlNode(std::move(name), std::move(config), NodeStatus::FAILURE, asynchronous) {}
};

}  // namespace servotree::bt
