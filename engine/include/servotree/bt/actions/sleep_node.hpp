// Sleep: RUNNING for `msec` milliseconds, then SUCCESS. It does not block the tree: a timer
// thread wakes the tree when the time is up. Halting it cancels the timer.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include "servotree/bt/action_node.hpp"

namespace servotree::bt {

class TimerQueue;

class SleepNode : public StatefulActionNode {
 public:
  SleepNode(std::string name, NodeConfig config);
  ~SleepNode() override;

  static PortsList providedPorts() { return {InputPort<unsigned>("msec")}; }

 protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

 private:
  std::optional<unsigned> msec_literal_;
  std::uint64_t timer_id_ = 0;
  std::atomic<bool> timer_waiting_{false};  // cleared by the timer thread
  std::unique_ptr<TimerQueue> timer_;       // last: destroyed (and its thread joined) first
};

}  // namespace servotree::bt
