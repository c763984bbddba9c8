// TimerQueue: one worker thread waiting on a condition variable for the earliest due timer.
#include "timer_queue.hpp"

namespace servotree::bt {

TimerQueue::~TimerQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    pending_.clear();
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::uint64_t TimerQueue::add(std::chrono::milliseconds delay, Callback callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t id = next_id_++;
  pending_.emplace(Clock::now() + delay, Timer{id, std::move(callback)});
  // Started lazily: most nodes that own a queue never start a timer.
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  changed_.notify_all();
  return id;
}

void TimerQueue::waitUntilNotRunning(std::unique_lock<std::mutex>& lock, std::uint64_t id) {
  // Never wait for ourselves (a callback cancelling its own timer would deadlock).
  if (std::this_thread::get_id() == thread_.get_id()) return;
  changed_.wait(lock, [&] { return id == 0 ? running_id_ == 0 : running_id_ != id; });
}

void TimerQueue::cancel(std::uint64_t id) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (it->second.id == id) {
      pending_.erase(it);
      return;
    }
  }
  waitUntilNotRunning(lock, id);
}

void TimerQueue::cancelAll() {
  std::unique_lock<std::mutex> lock(mutex_);
  pending_.clear();
  waitUntilNotRunning(lock, 0);
}

void TimerQueue::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (pending_.empty()) {
      changed_.wait(lock);
      continue;
    }
    const auto due = pending_.begin()->first;
    if (Clock::now() < due) {
      changed_.wait_until(lock, due);
      continue;  // re-check: a timer may have been added, cancelled, or we were stopped
    }
    Timer timer = std::move(pending_.begin()->second);
    pending_.erase(pending_.begin());
    running_id_ = timer.id;
    lock.unlock();
    timer.callback();
    lock.lock();
    running_id_ = 0;
    changed_.notify_all();
  }
}

}  // namespace servotree::bt
