// Helpers for the node tests: leaves whose result a test controls and whose calls it counts,
// a factory with them registered, trees written as XML bodies, and a status-change recorder.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "servotree/bt/factory.hpp"

namespace servotree::bt::testing {

/// A stateful action that counts onStart / onRunning / onHalted. It stays RUNNING for
/// `running_ticks` ticks (port; -1 = until halted) and then returns `result` (port).
class CountingAction : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList providedPorts() {
    return {InputPort<int>("running_ticks", 0, "ticks spent RUNNING before finishing; -1: forever"),
            InputPort<NodeStatus>("result", NodeStatus::SUCCESS, "what it finishes with")};
  }
  int starts = 0;
  int runs = 0;
  int halts = 0;
  /// Overrides the `result` port from now on.
  void setResult(NodeStatus result) { result_ = result; }

 protected:
  NodeStatus onStart() override {
    ++starts;
    remaining_ = getInputOrThrow<int>("running_ticks");
    return remaining_ == 0 ? finish() : NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override {
    ++runs;
    if (remaining_ > 0) --remaining_;
    return remaining_ == 0 ? finish() : NodeStatus::RUNNING;
  }
  void onHalted() override { ++halts; }

 private:
  NodeStatus finish() const {
    return result_ != NodeStatus::IDLE ? result_ : getInputOrThrow<NodeStatus>("result");
  }
  int remaining_ = 0;
  NodeStatus result_ = NodeStatus::IDLE;
};

/// A leaf that returns whatever `next` says (any status, RUNNING too), counting ticks and halts.
class StubAction : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;
  static PortsList providedPorts() {
    return {InputPort<NodeStatus>("status", NodeStatus::SUCCESS, "the first status returned")};
  }
  NodeStatus next = NodeStatus::IDLE;  // IDLE: use the port
  int ticks = 0;
  int halts = 0;

 protected:
  NodeStatus tick() override {
    ++ticks;
    return next != NodeStatus::IDLE ? next : getInputOrThrow<NodeStatus>("status");
  }
  void halt() override {
    if (status() == NodeStatus::RUNNING) ++halts;
    resetStatus();
  }
};

/// Passes if `text` contains `part`; the failure message shows both.
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

/// The message of the exception `statement` throws ("" if it throws none).
#define SERVOTREE_ERROR_OF(statement)        \
  [&]() -> std::string {                     \
    try {                                    \
      statement;                             \
    } catch (const std::exception& e) {      \
      return e.what();                       \
    }                                        \
    return std::string();                    \
  }()

/// "<name>:<FROM>-><TO>" for every status change, in order.
class StatusRecorder {
 public:
  explicit StatusRecorder(Tree& tree)
      : handle_(tree.subscribeToStatusChanges([this](auto, const TreeNode& node, NodeStatus from, NodeStatus to) {
          changes.push_back(node.name() + ":" + std::string(toString(from)) + "->" + std::string(toString(to)));
        })) {}
  std::vector<std::string> changes;

 private:
  ObserverHandle handle_;
};

/// A factory with CountingAction and StubAction registered; trees are given as XML bodies.
class NodeTest : public ::testing::Test {
 protected:
  NodeTest() {
    factory.registerNodeType<CountingAction>("Counting");
    factory.registerNodeType<StubAction>("Stub");
  }

  /// A tree made of `body` as the content of a <BehaviorTree>.
  /// `blackboard`: the root blackboard (entries written before loading keep their types).
  Tree load(const std::string& body, Blackboard::Ptr blackboard = Blackboard::create()) {
    // A new tree ID each time: this factory's createTreeFromText keeps the trees it loaded.
    const std::string id = "Main" + std::to_string(++loaded_);
    return factory.createTreeFromText("<root BTCPP_format=\"4\" main_tree_to_execute=\"" + id + "\">\n"
                                      "<BehaviorTree ID=\"" + id + "\">\n" + body + "\n</BehaviorTree>\n</root>\n",
                                      std::move(blackboard));
  }

  /// The node called `name` in `tree`, as a T. Fails the test if there is none.
  template <typename T = TreeNode>
  static T& node(Tree& tree, const std::string& name) {
    T* found = nullptr;
    tree.applyVisitor([&](const TreeNode& n) {
      if (!found && n.name() == name) found = dynamic_cast<T*>(const_cast<TreeNode*>(&n));
    });
    if (!found) throw std::runtime_error("no node '" + name + "' of the expected type in the tree");
    return *found;
  }

  BehaviorTreeFactory factory;

 private:
  int loaded_ = 0;
};

}  // namespace servotree::bt::testing
