// Delay: waits `delay_msec` milliseconds (RUNNING, without busy-waiting: a timer thread wakes
// the tree), then ticks the child and returns what it returns.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class TimerQueue;

class DelayNode : public DecoratorNode {
 public:
  DelayNode(std::string name, NodeConfig config);
  ~DelayNode() override;

  static PortsList providedPorts() {
    return {InputPort<unsigned>("delay_msec", "Tick the child after a few milliseconds")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::optional<unsigned> msec_literal_;
  bool delay_started_ = false;
  std::uint64_t timer_id_ = 0;
  std::atomic<bool> delay_complete_{false};  // set by the timer thread
  std::unique_ptr<TimerQueue> timer_;        // last: destroyed (and its thread joined) first
};

}  // namespace servotree::bt
