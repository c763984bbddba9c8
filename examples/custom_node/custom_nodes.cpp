// An example node plugin: one stateful action and one condition, registered through the
// plugin entry point. Load it with `servotree run --plugin libcustom_nodes.so count.xml`.
#include <servotree/bt/factory.hpp>

namespace {

using namespace servotree::bt;

/// Counts from 1 to `target`, one step per tick, writing each value to `count`.
/// Shows the stateful action cycle: onStart, onRunning while RUNNING, onHalted.
class CountTo : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;

  static PortsList providedPorts() {
    return {InputPort<int>("target", 3, "the last number to count to"),
            OutputPort<int>("count", "{count}", "the number reached so far")};
  }

 protected:
  NodeStatus onStart() override {
    target_ = getInputOrThrow<int>("target");
    if (target_ < 1) throw RuntimeError(describe() + ": target must be at least 1, got " + std::to_string(target_));
    count_ = 0;
    return onRunning();
  }
  NodeStatus onRunning() override {
    ++count_;
    if (auto written = setOutput("count", count_); !written) throw RuntimeError(written.error());
    return count_ >= target_ ? NodeStatus::SUCCESS : NodeStatus::RUNNING;
  }
  void onHalted() override { count_ = 0; }

 private:
  int target_ = 0;
  int count_ = 0;
};

/// SUCCESS when `value` is greater than `threshold`.
class IsAbove : public ConditionNode {
 public:
  using ConditionNode::ConditionNode;

  static PortsList providedPorts() {
    return {InputPort<double>("value", "the number to compare"),
            InputPort<double>("threshold", 0.0, "the number it must exceed")};
  }

 protected:
  NodeStatus tick() override {
    const double value = getInputOrThrow<double>("value");
    return value > getInputOrThrow<double>("threshold") ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};

}  // namespace

SERVOTREE_REGISTER_NODES(factory) {
  factory.registerNodeType<CountTo>("CountTo");
  factory.registerNodeType<IsAbove>("IsAbove");
}
