// What ReactiveSequence and ReactiveFallback share: every tick starts again from the first
// child, so an earlier child (a condition, a higher priority) can interrupt a RUNNING later one;
// the first child whose result is decisive ends the run (FAILURE for the sequence, SUCCESS for
// the fallback).
#pragma once

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

class ReactiveControlNode : public ControlNode {
 protected:
  /// `decisive`: the child result that ends the run with that result (all children reset);
  /// when every child returned the other result, the node returns it (SKIPPED if all skipped).
  ReactiveControlNode(std::string name, NodeConfig config, NodeStatus decisive)
      : ControlNode(std::move(name), std::move(config)),
        decisive_(decisive),
        exhausted_(decisive == NodeStatus::FAILURE ? NodeStatus::SUCCESS : NodeStatus::FAILURE) {}

  NodeStatus tick() override;

 private:
  const NodeStatus decisive_;
  const NodeStatus exhausted_;
};

}  // namespace servotree::bt
