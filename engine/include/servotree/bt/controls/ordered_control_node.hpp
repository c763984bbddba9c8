// What Sequence and Fallback share: they are mirror images. Both tick their children in order,
// resume a RUNNING child on the next tick without ticking the earlier ones again, and stop at
// the first child whose result decides the whole (FAILURE for a Sequence, SUCCESS for a Fallback).
#pragma once

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

class OrderedControlNode : public ControlNode {
 protected:
  /// `decisive`: the child result that ends the run with that result, after halting and
  /// resetting every child. The other result moves on to the next child; when there is none,
  /// the node returns it (SKIPPED if every child was skipped).
  /// `asynchronous`: yield to the tree between children (BT.CPP's AsyncSequence/AsyncFallback).
  OrderedControlNode(std::string name, NodeConfig config, NodeStatus decisive, bool asynchronous)
      : ControlNode(std::move(name), std::move(config)),
        decisive_(decisive),
        exhausted_(decisive == NodeStatus::FAILURE ? NodeStatus::SUCCESS : NodeStatus::FAILURE),
        asynchronous_(asynchronous) {}

  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_child_ = 0;
  std::size_t skipped_count_ = 0;
  const NodeStatus decisive_;
  const NodeStatus exhausted_;
  const bool asynchronous_;
};

}  // namespace servotree::bt
