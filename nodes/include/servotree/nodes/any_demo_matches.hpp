// AnyDemoMatches: "is any block left to do?" Ranks the pool against the live view as
// SelectDemo does and answers whether some candidate fits. See docs/nodes.md.
#pragma once

#include "servotree/nodes/pool_ranking.hpp"
#include "servotree/nodes/task_node.hpp"

namespace servotree::nodes {

/// SUCCESS when some candidate scores below `max_score`. Does not count as a selection (the
/// random distance's draw is not advanced). Reports a "check" step with every score.
class AnyDemoMatches : public RankingNode<bt::ConditionNode> {
 public:
  using RankingNode::RankingNode;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription =
      "SUCCESS when some demonstration's first frame of `part` fits the live view (any block left to do).";
  /// Default limit for the reprojection distance: a block the demo shows scores well below it in
  /// the shipped scene, a view where that block is gone well above (docs/nodes.md).
  static constexpr double kDefaultMaxScore = 60.0;

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace servotree::nodes
