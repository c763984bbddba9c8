// DecoratorNode: a node with exactly one child that changes how it runs or what it returns.
// The built-in ones are in decorators/; a user decorator subclasses this one.
#pragma once

#include "servotree/bt/tree_node.hpp"

namespace servotree::bt {

class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::Decorator; }

  void setChild(TreeNode* child) { child_ = child; }
  TreeNode* child() const { return child_; }

  /// Ticks as TreeNode does, then resets a child that has finished (as BehaviorTree.CPP does).
  NodeStatus executeTick() override;

 protected:
  void halt() override;
  /// Halts the child if it is running and resets it to IDLE.
  void resetChild();

  TreeNode* child_ = nullptr;
};

}  // namespace servotree::bt
