// Fallback: ticks its children in order until one succeeds; fails when all of them failed.
// A RUNNING child is resumed on the next tick without ticking the earlier ones again.
// Also AsyncFallback, which returns RUNNING (and asks to be woken up) after each failed child.
#pragma once

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

/// SUCCESS as soon as a child succeeds (after halting and resetting every child); FAILURE
/// when all failed (SKIPPED if all were skipped); RUNNING while the current child runs.
class FallbackNode : public ControlNode {
 public:
  /// `asynchronous`: yield to the tree between children (BehaviorTree.CPP's AsyncFallback).
  FallbackNode(std::string name, NodeConfig config, bool asynchronous = false)
      : ControlNode(std::move(name), std::move(config)), asynchronous_(asynchronous) {}

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_child_ = 0;
  std::size_t skipped_count_ = 0;
  bool asynchronous_;
};

}  // namespace servotree::bt
