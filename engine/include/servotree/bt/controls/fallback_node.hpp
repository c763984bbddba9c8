// Fallback: ticks its children in order until one succeeds; fails when all of them failed.
// Also AsyncFallback, which returns RUNNING (and asks to be woken up) after each failed child.
#pragma once

#include "servotree/bt/controls/ordered_control_node.hpp"

namespace servotree::bt {

/// SUCCESS as soon as a child succeeds (after halting and resetting every child); FAILURE
/// when all failed (SKIPPED if all were skipped); RUNNING while the current child runs.
class FallbackNode : public OrderedControlNode {
 public:
  /// `asynchronous`: yield to the tree between children (BehaviorTree.CPP's AsyncFallback).
  FallbackNode(std::string name, NodeConfig config, bool asynchronous = false)
      : OrderedControlNode(std::move(name), std::move(config), NodeStatus::SUCCESS, asynchronous) {}
};

}  // namespace servotree::bt
