// Small node types the engine tests use to observe what the engine does to a node.
#pragma once

#include <string>

#include "servotree/bt/factory.hpp"

namespace servotree::bt::tree_tests {

/// RUNNING for `ticks` ticks (port, default 2), then SUCCESS; counts starts, runs and halts
/// in the blackboard entries "<name>_starts", "<name>_runs", "<name>_halts".
class HaltCountingAction : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList providedPorts() { return {InputPort<int>("ticks", 2, "ticks spent RUNNING")}; }

 protected:
  NodeStatus onStart() override {
    bump("starts");
    remaining_ = getInputOrThrow<int>("ticks");
    return remaining_ > 0 ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
  }
  NodeStatus onRunning() override {
    bump("runs");
    return --remaining_ > 0 ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
  }
  void onHalted() override { bump("halts"); }

 private:
  void bump(const std::string& what) {
    const std::string key = name() + "_" + what;
    auto& bb = *config().blackboard;
    bb.set(key, bb.tryGet<int>(key).value_or(0) + 1);
  }
  int remaining_ = 0;
};

/// A factory with the test nodes registered.
inline void registerTestNodes(BehaviorTreeFactory& factory) {
  factory.registerNodeType<HaltCountingAction>("HaltCountingAction");
}

}  // namespace servotree::bt::tree_tests
