// What all nodes of one Tree share: the wake-up signal and the observers listening to them.
// Observers are tree-wide so that a node with nobody listening pays nothing for them.
#pragma once

#include <atomic>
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

/// The latest status change of one node, packed for a monitor that reads it from another
/// thread: (previous << 4) | status, both NodeStatus values.
using StatusMirrorCell = std::atomic<std::uint8_t>;
constexpr std::uint8_t packStatusChange(NodeStatus previous, NodeStatus status) {
  return static_cast<std::uint8_t>(static_cast<std::uint8_t>(previous) << 4 | static_cast<std::uint8_t>(status));
}

struct TreeContext {
  WakeUpSignal wake_up;
  /// Cells indexed by node uid that a monitor (the Groot2 publisher) reads; null when none.
  /// A status change costs one relaxed store here: no clock, no call, no lock, so that a
  /// monitor waiting for a client costs the tree nothing measurable.
  StatusMirrorCell* status_mirror = nullptr;
  std::vector<std::pair<std::uint64_t, StatusChangeCallback>> status_observers;
  std::vector<std::pair<std::uint64_t, TickCallback>> tick_observers;
  std::uint64_t next_observer_id = 1;
};

}  // namespace servotree::bt
