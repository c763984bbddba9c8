// What all nodes of one Tree share: the wake-up signal and the observers listening to them.
// Observers are tree-wide so that a node with nobody listening pays nothing for them.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <utility>
#include <vector>

#include "servotree/bt/status.hpp"

namespace servotree::bt {

class TreeNode;

/// Lets a node end the tree's sleep early ("tick me again soon").
class WakeUpSignal {
 public:
  void emit();
  /// Waits until emitted or `timeout` passes; true (and consumed) if it was emitted.
  bool waitFor(std::chrono::nanoseconds timeout);

 private:
  std::mutex mutex_;
  std::condition_variable condition_;
  bool ready_ = false;
};

using Clock = std::chrono::steady_clock;
/// Called on every status change of every node of the tree.
using StatusChangeCallback =
    std::function<void(Clock::time_point when, const TreeNode& node, NodeStatus previous, NodeStatus status)>;
/// Called after every tick() of every node, with how long it took.
using TickCallback = std::function<void(const TreeNode& node, NodeStatus result, std::chrono::nanoseconds duration)>;

struct TreeContext {
  WakeUpSignal wake_up;
  std::vector<std::pair<std::uint64_t, StatusChangeCallback>> status_observers;
  std::vector<std::pair<std::uint64_t, TickCallback>> tick_observers;
  std::uint64_t next_observer_id = 1;
};

}  // namespace servotree::bt
