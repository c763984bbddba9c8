// Tests of TryCatch, as BehaviorTree.CPP's: the try block as a Sequence, the catch child run
// after a try failure (in the same tick, resumed while RUNNING, FAILURE whatever it returns),
// skipped children, halting with and without catch_on_halt, and the child count at load.
#include <algorithm>

#include "test_helpers.hpp"

namespace servotree::bt::testing {
namespace {

using TryCatch = NodeTest;

TEST_F(TryCatch, SucceedsWhenTheTryBlockSucceedsWithoutRunningCatch) {
  Tree tree = load(R"(<TryCatch> <Stub name="a"/> <Stub name="b"/> <Stub name="catch"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 1);
  EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 0);
  EXPECT_EQ(node(tree, "a").status(), NodeStatus::IDLE);
}

TEST_F(TryCatch, TryFailureRunsCatchInTheSameTickAndFails) {
  Tree tree = load(R"(<TryCatch> <Stub name="a"/> <Stub name="bad" status="FAILURE"/> <Stub name="later"/> <Stub name="catch"/> </TryCatch>)");
  StatusRecorder recorder(tree);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
  EXPECT_EQ(node<StubAction>(tree, "later").ticks, 0);
  EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 1);
  // The try block is reset before the catch child starts.
  const auto& changes = recorder.changes;
  const auto bad_reset = std::find(changes.begin(), changes.end(), "bad:FAILURE->IDLE");
  const auto catch_start = std::find(changes.begin(), changes.end(), "catch:IDLE->SUCCESS");
  ASSERT_NE(bad_reset, changes.end());
  ASSERT_NE(catch_start, changes.end());
  EXPECT_LT(bad_reset, catch_start);
  tree.applyVisitor([](const TreeNode& n) { EXPECT_EQ(n.status(), NodeStatus::IDLE) << n.name(); });
}

TEST_F(TryCatch, FailsWhateverTheCatchChildReturns) {
  for (const char* result : {"SUCCESS", "FAILURE"}) {
    Tree tree = load(std::string(R"(<TryCatch> <AlwaysFailure/> <Stub name="catch" status=")") + result + R"("/> </TryCatch>)");
    EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE) << result;
    EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 1) << result;
  }
  Tree skipped = load(R"(<TryCatch> <AlwaysFailure/> <Stub name="catch" _skipIf="true"/> </TryCatch>)");
  EXPECT_EQ(skipped.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(TryCatch, ResumesARunningTryChildWithoutTickingEarlierOnes) {
  Tree tree = load(R"(<TryCatch> <Stub name="a"/> <Counting name="work" running_ticks="2"/> <Stub name="catch"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
  EXPECT_EQ(node<CountingAction>(tree, "work").starts, 1);
  EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 0);
}

TEST_F(TryCatch, RunningCatchIsResumedUntilItFinishesWithoutTheTryBlock) {
  Tree tree = load(R"(<TryCatch> <Stub name="bad" status="FAILURE"/> <Counting name="catch" running_ticks="2" result="SUCCESS"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "bad").ticks, 1);
  auto& cleanup = node<CountingAction>(tree, "catch");
  EXPECT_EQ(cleanup.starts, 1);
  EXPECT_EQ(cleanup.runs, 2);
}

TEST_F(TryCatch, NextRunStartsAgainAtTheFirstTryChild) {
  Tree tree = load(R"(<TryCatch> <Stub name="a"/> <Stub name="b" status="FAILURE"/> <Stub name="catch"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  node<StubAction>(tree, "b").next = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 2);
  EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 1);  // only after the first run's failure
}

TEST_F(TryCatch, SkippedTryChildrenAreSteppedOverAndAllSkippedIsSkipped) {
  Tree some = load(R"(<TryCatch> <Stub name="a" _skipIf="true"/> <Stub name="b"/> <Stub name="catch"/> </TryCatch>)");
  EXPECT_EQ(some.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(some, "a").ticks, 0);
  EXPECT_EQ(node<StubAction>(some, "b").ticks, 1);

  // The catch child is not part of the count: skipping the whole try block is not a failure.
  Tree all = load(R"(<TryCatch> <Stub _skipIf="true"/> <Stub _skipIf="true"/> <Stub name="catch"/> </TryCatch>)");
  EXPECT_EQ(all.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(node<StubAction>(all, "catch").ticks, 0);
}

TEST_F(TryCatch, HaltWithoutCatchOnHaltHaltsTheTryBlockOnly) {
  Tree tree = load(R"(<TryCatch> <Counting name="work" running_ticks="-1"/> <Stub name="catch"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "work").halts, 1);
  EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 0);
}

TEST_F(TryCatch, CatchOnHaltRunsTheCatchChildOnceAfterHaltingTheTryBlock) {
  Tree tree = load(R"(<TryCatch catch_on_halt="true"> <Stub name="a"/> <Counting name="work" running_ticks="-1"/> <Stub name="catch"/> </TryCatch>)");
  StatusRecorder recorder(tree);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "work").halts, 1);
  EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 1);
  const auto& changes = recorder.changes;
  EXPECT_LT(std::find(changes.begin(), changes.end(), "work:RUNNING->IDLE"),
            std::find(changes.begin(), changes.end(), "catch:IDLE->SUCCESS"));
  tree.applyVisitor([](const TreeNode& n) { EXPECT_EQ(n.status(), NodeStatus::IDLE) << n.name(); });
  // A new run starts with the try block, not with the catch child.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 2);
  EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 1);
}

TEST_F(TryCatch, CatchOnHaltHaltsACatchChildThatIsStillRunning) {
  Tree tree = load(R"(<TryCatch catch_on_halt="true"> <Counting name="work" running_ticks="-1"/> <Counting name="catch" running_ticks="-1"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  auto& cleanup = node<CountingAction>(tree, "catch");
  EXPECT_EQ(cleanup.starts, 1);
  EXPECT_EQ(cleanup.halts, 1);
  EXPECT_EQ(cleanup.status(), NodeStatus::IDLE);
}

TEST_F(TryCatch, CatchOnHaltDoesNotStartTheCatchChildAgainWhileItRuns) {
  Tree tree = load(R"(<TryCatch catch_on_halt="true"> <AlwaysFailure/> <Counting name="catch" running_ticks="-1"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  auto& cleanup = node<CountingAction>(tree, "catch");
  EXPECT_EQ(cleanup.starts, 1);
  EXPECT_EQ(cleanup.runs, 0);
  EXPECT_EQ(cleanup.halts, 1);
}

TEST_F(TryCatch, CatchOnHaltRunsWhenAReactiveParentInterruptsTheTryBlock) {
  Tree tree = load(R"(
    <ReactiveSequence>
      <Stub name="safe"/>
      <TryCatch catch_on_halt="{cleanup}">
        <Counting name="work" running_ticks="-1"/>
        <Stub name="retreat"/>
      </TryCatch>
    </ReactiveSequence>)");
  tree.rootBlackboard()->set("cleanup", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  node<StubAction>(tree, "safe").next = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<CountingAction>(tree, "work").halts, 1);
  EXPECT_EQ(node<StubAction>(tree, "retreat").ticks, 1);
}

TEST_F(TryCatch, UnreadableCatchOnHaltIsAnErrorAfterTheHalt) {
  Tree tree = load(R"(<TryCatch name="guarded" catch_on_halt="{cleanup}"> <Counting name="work" running_ticks="-1"/> <Stub name="catch"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  const std::string error = SERVOTREE_ERROR_OF(tree.haltTree());
  EXPECT_TRUE(Contains(error, "node 'guarded' (TryCatch)")) << error;
  EXPECT_TRUE(Contains(error, "catch_on_halt")) << error;
  EXPECT_TRUE(Contains(error, "halted without running the catch child")) << error;
  EXPECT_EQ(node<CountingAction>(tree, "work").halts, 1);
  EXPECT_EQ(node<StubAction>(tree, "catch").ticks, 0);
  EXPECT_EQ(node(tree, "guarded").status(), NodeStatus::IDLE);
}

TEST_F(TryCatch, CatchChildThatThrowsOnHaltLeavesTheTreeIdle) {
  Tree tree = load(R"(<TryCatch name="guarded" catch_on_halt="true"> <Counting name="work" running_ticks="-1"/> <Script name="catch" code="x := missing + 1"/> </TryCatch>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  const std::string error = SERVOTREE_ERROR_OF(tree.haltTree());
  EXPECT_TRUE(Contains(error, "missing")) << error;
  EXPECT_EQ(node<CountingAction>(tree, "work").halts, 1);
  tree.applyVisitor([](const TreeNode& n) { EXPECT_EQ(n.status(), NodeStatus::IDLE) << n.name(); });
}

TEST_F(TryCatch, DestroyingARunningTreeWhoseCatchThrowsDoesNotEscape) {
  // ~Tree halts what still runs; the catch child's error must not reach std::terminate.
  EXPECT_NO_THROW({
    Tree tree = load(R"(<TryCatch catch_on_halt="true"> <Counting running_ticks="-1"/> <Script code="x := missing + 1"/> </TryCatch>)");
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  });
}

TEST_F(TryCatch, NeedsATryChildAndACatchChildAtLoad) {
  const std::string error = SERVOTREE_ERROR_OF(load(R"(<TryCatch> <AlwaysSuccess/> </TryCatch>)"));
  EXPECT_TRUE(Contains(error, "control node 'TryCatch' needs at least 2 children, it has 1")) << error;
}

TEST_F(TryCatch, CatchOnHaltLiteralIsCheckedAtLoad) {
  const std::string error = SERVOTREE_ERROR_OF(load(R"(<TryCatch catch_on_halt="perhaps"> <AlwaysSuccess/> <AlwaysSuccess/> </TryCatch>)"));
  EXPECT_TRUE(Contains(error, "port 'catch_on_halt' (bool): cannot convert 'perhaps' to bool")) << error;
}

}  // namespace
}  // namespace servotree::bt::testing
