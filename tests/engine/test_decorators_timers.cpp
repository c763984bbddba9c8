// Tests of the timed decorators, Timeout and Delay, and of the timer queue behind them and
// Sleep. Times are a few tens of ms; no test asserts speed, only order and wake-ups.
#include "test_helpers.hpp"

#include <atomic>

#include "../../engine/src/timer_queue.hpp"

namespace servotree::bt::testing {
namespace {

using Timers = NodeTest;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

TEST_F(Timers, Timeout_FailsAndHaltsAChildThatRunsTooLong) {
  Tree tree = load(R"(<Timeout msec="20"> <Counting name="act" running_ticks="-1"/> </Timeout>)");
  const auto start = Clock::now();
  // The timer wakes the tree: no need to wait for the 10 s tick period.
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(10000)), NodeStatus::FAILURE);
  EXPECT_GE(Clock::now() - start, milliseconds(20));
  EXPECT_LT(Clock::now() - start, milliseconds(5000));
  auto& act = node<CountingAction>(tree, "act");
  EXPECT_EQ(act.halts, 1);
  EXPECT_EQ(act.status(), NodeStatus::IDLE);
}

TEST_F(Timers, Timeout_ReturnsTheChildResultWhenItFinishesInTime) {
  Tree tree = load(R"(<Timeout msec="10000"> <Counting name="act" running_ticks="2" result="FAILURE"/> </Timeout>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<CountingAction>(tree, "act").halts, 0);
  // The timer was cancelled with the child's completion: no wake-up comes.
  EXPECT_FALSE(tree.sleep(milliseconds(1)));
}

TEST_F(Timers, Timeout_ZeroMsecMeansNoTimeout) {
  Tree tree = load(R"(<Timeout msec="0"> <Counting running_ticks="2"/> </Timeout>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_FALSE(tree.sleep(milliseconds(20)));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Timers, Timeout_HaltCancelsTheTimer) {
  Tree tree = load(R"(<Timeout msec="20"> <Counting name="act" running_ticks="-1"/> </Timeout>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "act").halts, 1);
  EXPECT_FALSE(tree.sleep(milliseconds(50)));
  // A new run has a new timeout: the old one does not fail it.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<CountingAction>(tree, "act").starts, 2);
}

TEST_F(Timers, Delay_TicksTheChildOnlyAfterTheDelay) {
  Tree tree = load(R"(<Delay delay_msec="30"> <Stub name="act"/> </Delay>)");
  const auto start = Clock::now();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 0);
  EXPECT_TRUE(tree.sleep(std::chrono::seconds(5)));  // woken by the timer
  EXPECT_GE(Clock::now() - start, milliseconds(30));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 1);
  // The next run waits again.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
}

TEST_F(Timers, Delay_ReturnsWhatTheChildReturnsOnceTheDelayIsOver) {
  Tree tree = load(R"(<Delay delay_msec="1"> <Counting name="act" running_ticks="1" result="FAILURE"/> </Delay>)");
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(1000)), NodeStatus::FAILURE);
  EXPECT_EQ(node<CountingAction>(tree, "act").starts, 1);
}

TEST_F(Timers, Delay_HaltCancelsTheDelayAndHaltsTheChild) {
  Tree tree = load(R"(<Delay delay_msec="20"> <Stub name="act"/> </Delay>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_FALSE(tree.sleep(milliseconds(50)));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // a new delay starts
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 0);
}

TEST(TimerQueue, CallsCallbacksInTheOrderOfTheirTimes) {
  TimerQueue queue;
  std::mutex mutex;
  std::vector<int> order;
  std::atomic<int> done{0};
  auto record = [&](int value) {
    return [&, value] {
      std::lock_guard<std::mutex> lock(mutex);
      order.push_back(value);
      ++done;
    };
  };
  queue.add(milliseconds(30), record(3));
  queue.add(milliseconds(10), record(1));
  queue.add(milliseconds(20), record(2));
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (done < 3 && Clock::now() < deadline) std::this_thread::sleep_for(milliseconds(1));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
}

TEST(TimerQueue, CancelledTimersNeverFire) {
  std::atomic<int> fired{0};
  {
    TimerQueue queue;
    const auto first = queue.add(milliseconds(10), [&] { ++fired; });
    queue.add(milliseconds(10), [&] { fired += 10; });
    queue.cancel(first);
    std::this_thread::sleep_for(milliseconds(40));
    EXPECT_EQ(fired, 10);
    queue.add(milliseconds(10), [&] { ++fired; });
    queue.cancelAll();
    std::this_thread::sleep_for(milliseconds(30));
  }
  EXPECT_EQ(fired, 10);
}

TEST(TimerQueue, DestroyingTheQueueDropsPendingTimersWithoutWaiting) {
  std::atomic<bool> fired{false};
  const auto start = Clock::now();
  {
    TimerQueue queue;
    queue.add(std::chrono::seconds(30), [&] { fired = true; });
  }
  EXPECT_FALSE(fired);
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(10));
}

}  // namespace
}  // namespace servotree::bt::testing
