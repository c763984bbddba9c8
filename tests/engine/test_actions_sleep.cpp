// Tests of Sleep: RUNNING until the time has passed, waking the tree instead of making it
// poll, and cancelled by a halt. Times are a few tens of ms; no test asserts speed.
#include <filesystem>
#include <system_error>

#include "servotree/bt/actions/sleep_node.hpp"
#include "test_helpers.hpp"

namespace servotree::bt::testing {
namespace {

using Sleeps = NodeTest;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

TEST_F(Sleeps, Sleep_RunsForMsecThenSucceeds) {
  Tree tree = load(R"(<Sleep msec="30"/>)");
  const auto start = Clock::now();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  // The timer wakes the tree: the sleep ends long before this 5 s period.
  EXPECT_TRUE(tree.sleep(std::chrono::seconds(5)));
  EXPECT_GE(Clock::now() - start, milliseconds(30));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Sleeps, Sleep_WakesTickWhileRunningBeforeTheTickPeriod) {
  Tree tree = load(R"(<Sequence> <Sleep msec="20"/> <Sleep msec="20"/> </Sequence>)");
  const auto start = Clock::now();
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(10000)), NodeStatus::SUCCESS);
  EXPECT_LT(Clock::now() - start, milliseconds(5000));
}

TEST_F(Sleeps, Sleep_ZeroMsecSucceedsAtOnce) {
  Tree tree = load(R"(<Sleep msec="0"/>)");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Sleeps, Sleep_HaltCancelsTheTimer) {
  Tree tree = load(R"(<Sleep msec="20"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_FALSE(tree.sleep(milliseconds(60)));  // no wake-up from the cancelled timer
  // Ticked again, it sleeps afresh.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
}

TEST_F(Sleeps, Sleep_ReadsMsecFromTheBlackboard) {
  auto blackboard = Blackboard::create();
  blackboard->set("wait_ms", 0u);
  Tree tree = load(R"(<Sleep msec="{wait_ms}"/>)", blackboard);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

// Threads of this process now (Linux: one entry per thread in /proc/self/task); -1 elsewhere.
int threadCount() {
  std::error_code error;
  int count = 0;
  for (std::filesystem::directory_iterator it("/proc/self/task", error), end; !error && it != end; it.increment(error))
    ++count;
  return error ? -1 : count;
}

// When it fires, the Sleep's timer wakes the tree context its node is attached to; here a context
// the test owns, which outlives the tree. While the tree lives the timer fires into it (the probe
// works); once the tree is destroyed, the timer must neither fire (the probe stays unwoken well
// past the sleep's time) nor keep its thread, and the destruction must not wait for it.
TEST_F(Sleeps, Sleep_TreeDestroyedWhileSleepingStopsItsTimer) {
  // Ticks the tree's Sleep "nap" once, attached to `probe` before its timer starts (so the
  // timer's thread only ever sees the probe).
  const auto sleeping = [](Tree& tree, TreeContext& probe) {
    node<SleepNode>(tree, "nap").attachToTree(&probe);
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  };
  {
    TreeContext probe;
    Tree tree = load(R"(<Sleep name="nap" msec="30"/>)");
    sleeping(tree, probe);
    ASSERT_TRUE(probe.wake_up.waitFor(std::chrono::seconds(5))) << "the timer of a living tree wakes the probe";
  }

  const int threads_before = threadCount();
  TreeContext probe;
  {
    Tree tree = load(R"(<Sleep name="nap" msec="50"/>)");
    sleeping(tree, probe);
    if (threads_before >= 0) {
      EXPECT_EQ(threadCount(), threads_before + 1) << "the timer runs on a thread of its own";
    }
  }
  EXPECT_FALSE(probe.wake_up.waitFor(milliseconds(300))) << "the destroyed tree's timer fired";
  if (threads_before >= 0) {
    EXPECT_EQ(threadCount(), threads_before) << "the timer's thread outlived the tree";
  }

  const auto start = Clock::now();
  {
    Tree tree = load(R"(<Sleep name="nap" msec="10000"/>)");
    sleeping(tree, probe);
  }
  EXPECT_LT(Clock::now() - start, milliseconds(5000)) << "destroying the tree waited for the 10 s sleep";
  EXPECT_FALSE(probe.wake_up.waitFor(milliseconds(0)));
  if (threads_before >= 0) {
    EXPECT_EQ(threadCount(), threads_before);
  }
}

}  // namespace
}  // namespace servotree::bt::testing
