// Tests of Sleep: RUNNING until the time has passed, waking the tree instead of making it
// poll, and cancelled by a halt. Times are a few tens of ms; no test asserts speed.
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

TEST_F(Sleeps, Sleep_TreeDestroyedWhileSleepingStopsItsTimer) {
  auto blackboard = Blackboard::create();
  {
    Tree tree = load(R"(<Sleep msec="10000"/>)", blackboard);
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  }  // must not wait 10 s nor leave a thread behind
  SUCCEED();
}

}  // namespace
}  // namespace servotree::bt::testing
