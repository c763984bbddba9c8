// TimerQueue: runs short callbacks at given times on one background thread, so that Timeout,
// Delay and Sleep wait without busy-waiting. The thread starts with the first timer and is
// joined when the queue is destroyed: it never outlives the node that owns the queue.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

namespace servotree::bt {

class TimerQueue {
 public:
  using Clock = std::chrono::steady_clock;
  using Callback = std::function<void()>;

  TimerQueue() = default;
  /// Cancels every pending timer and joins the thread.
  ~TimerQueue();
  TimerQueue(const TimerQueue&) = delete;
  TimerQueue& operator=(const TimerQueue&) = delete;

  /// Calls `callback` on the queue's thread once `delay` has passed; returns its id (never 0).
  /// Callbacks must be short and must not call back into the queue.
  std::uint64_t add(std::chrono::milliseconds delay, Callback callback);
  /// Removes timer `id`. When it returns, the callback has either run to its end or never
  /// will. No effect for an unknown or finished id.
  void cancel(std::uint64_t id);
  void cancelAll();

 private:
  void run();
  void waitUntilNotRunning(std::unique_lock<std::mutex>& lock, std::uint64_t id);

  struct Timer {
    std::uint64_t id;
    Callback callback;
  };
  std::mutex mutex_;
  std::condition_variable changed_;
  // Pending timers by due time (a multimap keeps equal times in insertion order).
  std::multimap<Clock::time_point, Timer> pending_;
  std::uint64_t next_id_ = 1;
  std::uint64_t running_id_ = 0;  // the timer whose callback runs now, 0 if none
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace servotree::bt
