// Timeout: FAILURE if the child is still RUNNING `msec` milliseconds after it started; the
// child is then halted. A timer thread wakes the tree when the time is up (no busy wait);
// the halt itself happens in the tree's thread, on the tick that the wake-up causes.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class TimerQueue;

class TimeoutNode : public DecoratorNode {
 public:
  TimeoutNode(std::string name, NodeConfig config);
  ~TimeoutNode() override;

  static PortsList providedPorts() {
    return {InputPort<unsigned>("msec", "After a certain amount of time, halt() the child if it is still running.")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::optional<unsigned> msec_literal_;
  bool timeout_started_ = false;
  std::uint64_t timer_id_ = 0;
  std::atomic<bool> timed_out_{false};  // set by the timer thread
  std::unique_ptr<TimerQueue> timer_;   // last: destroyed (and its thread joined) first
};

}  // namespace servotree::bt
