// SubTreeNode: the node a <SubTree ID="..."/> element becomes. Its child is the root of the
// subtree instance, which has a blackboard of its own (see blackboard.hpp for remapping).
#pragma once

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class SubTreeNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  NodeType type() const override { return NodeType::SubTree; }
  /// The <BehaviorTree ID> this node instantiates.
  const std::string& subtreeId() const { return subtree_id_; }
  void setSubtreeId(std::string id) { subtree_id_ = std::move(id); }

 protected:
  NodeStatus tick() override;

 private:
  std::string subtree_id_;
};

}  // namespace servotree::bt
