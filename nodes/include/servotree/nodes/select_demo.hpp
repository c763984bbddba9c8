// SelectDemo: conditional demo selection as a tree node. Observes once, ranks the pool's
// candidates against the live view with one of the paper's distances and writes the best
// demonstration's name, its object and its score. See docs/nodes.md.
#pragma once

#include "servotree/nodes/pool_ranking.hpp"
#include "servotree/nodes/task_node.hpp"

namespace servotree::nodes {

/// SUCCESS with `demo`, `object`, `score` set; FAILURE (with `reason`) when no candidate has a
/// finite score or the best is above `max_score`. Reports a "select" step with every
/// candidate's score. Each tick is one selection: it advances TaskContext::selections, the
/// random distance's draw. Invalid ports (unknown distance, missing weight file, a filter the
/// pool cannot satisfy, an empty pool) throw bt::RuntimeError naming the node.
class SelectDemo : public RankingNode<bt::SyncActionNode> {
 public:
  using RankingNode::RankingNode;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription =
      "Observes once and picks the demonstration whose first frame of `part` best fits the live view.";

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace servotree::nodes
