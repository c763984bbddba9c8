// Leaf node kinds a user subclasses:
//   SyncActionNode      tick() returns SUCCESS or FAILURE at once;
//   ConditionNode       the same, shown as a condition (checks, never acts);
//   StatefulActionNode  long actions: onStart() / onRunning() / onHalted(), one step per tick;
//   SimpleActionNode / SimpleConditionNode  the same from a lambda (factory.registerSimpleAction).
#pragma once

#include <functional>

#include "servotree/bt/tree_node.hpp"

namespace servotree::bt {

namespace detail {
/// Throws the LogicError for a synchronous node that returned RUNNING or IDLE.
[[noreturn]] void throwNotFinished(const TreeNode& node, NodeStatus status, const char* kind);
}  // namespace detail

class ActionNodeBase : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::Action; }
};

/// An action that finishes within its tick. Returning RUNNING is a LogicError.
class SyncActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;
  NodeStatus executeTick() override {
    const NodeStatus status = TreeNode::executeTick();
    if (status == NodeStatus::RUNNING || status == NodeStatus::IDLE)
      detail::throwNotFinished(*this, status, "synchronous action");
    return status;
  }

 protected:
  void halt() override { resetStatus(); }
};

/// A check: must return SUCCESS or FAILURE and have no side effects on the world.
class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::Condition; }
  NodeStatus executeTick() override {
    const NodeStatus status = TreeNode::executeTick();
    if (status == NodeStatus::RUNNING || status == NodeStatus::IDLE)
      detail::throwNotFinished(*this, status, "condition");
    return status;
  }

 protected:
  void halt() override { resetStatus(); }
};

/// An action that runs over several ticks: onStart() on the first, onRunning() on the next
/// ones while it returns RUNNING, onHalted() if its parent stops it while RUNNING.
class StatefulActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;

 protected:
  virtual NodeStatus onStart() = 0;
  virtual NodeStatus onRunning() = 0;
  virtual void onHalted() = 0;
  bool isHaltRequested() const { return halt_requested_; }

  NodeStatus tick() final;
  void halt() final;

 private:
  bool halt_requested_ = false;
};

/// The signature of a lambda action or condition.
using SimpleTickFunctor = std::function<NodeStatus(TreeNode& self)>;

class SimpleActionNode : public SyncActionNode {
 public:
  SimpleActionNode(std::string name, NodeConfig config, SimpleTickFunctor functor)
      : SyncActionNode(std::move(name), std::move(config)), functor_(std::move(functor)) {}

 protected:
  NodeStatus tick() override { return functor_(*this); }

 private:
  SimpleTickFunctor functor_;
};

class SimpleConditionNode : public ConditionNode {
 public:
  SimpleConditionNode(std::string name, NodeConfig config, SimpleTickFunctor functor)
      : ConditionNode(std::move(name), std::move(config)), functor_(std::move(functor)) {}

 protected:
  NodeStatus tick() override { return functor_(*this); }

 private:
  SimpleTickFunctor functor_;
};

}  // namespace servotree::bt
