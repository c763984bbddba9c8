// Sequence: ticks its children in order while they succeed and fails at the first failure.
// A RUNNING child is resumed on the next tick without ticking the earlier ones again.
// Also AsyncSequence, which returns RUNNING (and asks to be woken up) after each child.
#pragma once

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

/// SUCCESS when every child succeeded (SKIPPED if all were skipped); FAILURE as soon as one
/// fails, after halting and resetting every child; RUNNING while the current child runs.
class SequenceNode : public ControlNode {
 public:
  /// `asynchronous`: yield to the tree between children (BehaviorTree.CPP's AsyncSequence).
  SequenceNode(std::string name, NodeConfig config, bool asynchronous = false)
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
