// ControlNode: a node with children that decides which of them to tick (Sequence, Fallback, ...).
// The built-in ones are in controls/; a user control node subclasses this one.
#pragma once

#include <vector>

#include "servotree/bt/tree_node.hpp"

namespace servotree::bt {

class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::Control; }

  void addChild(TreeNode* child) { children_.push_back(child); }
  std::size_t childrenCount() const { return children_.size(); }
  const std::vector<TreeNode*>& children() const { return children_; }

 protected:
  /// Halts the running children and resets all of them to IDLE, then this node.
  void halt() override;
  /// Halts child `index` if it is running, and resets it to IDLE.
  void haltChild(std::size_t index);
  /// Halts every running child and resets every child to IDLE.
  void resetChildren();

  std::vector<TreeNode*> children_;
};

}  // namespace servotree::bt
