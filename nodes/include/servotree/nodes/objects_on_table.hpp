// ObjectsOnTable: is an object left to do on the table? Judged from the wrist depth alone (the
// table plane and block-sized clusters above it, servo/table_clusters.hpp): it does not depend
// on how well some demonstration matches, so a block no demo resembles still counts. See
// docs/nodes.md.
#pragma once

#include "servotree/nodes/task_node.hpp"

namespace servotree::nodes {

/// SUCCESS when at least `min_count` block-sized clusters stand on the table in the current
/// view; FAILURE (with the count) otherwise. Blocks inside the box are hidden by its lid and the
/// box itself is too tall and too large to count.
class ObjectsOnTable : public TaskNode<bt::ConditionNode> {
 public:
  using TaskNode::TaskNode;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription =
      "SUCCESS when block-sized objects stand on the table in the wrist view (depth only).";

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace servotree::nodes
