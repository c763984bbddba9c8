// Tests of Parallel (success_count / failure_count, negative thresholds, early halting) and
// ParallelAll (max_failures, waits for every child), as in BehaviorTree.CPP v4.
#include "test_helpers.hpp"

namespace servotree::bt::testing {
namespace {

using Parallels = NodeTest;

TEST_F(Parallels, Parallel_ByDefaultSucceedsWhenAllSucceed) {
  Tree tree = load(R"(<Parallel> <Counting name="a" running_ticks="1"/> <Counting name="b" running_ticks="2"/> </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  // A finished child is not ticked again while the others run.
  EXPECT_EQ(node<CountingAction>(tree, "a").starts, 1);
  EXPECT_EQ(node<CountingAction>(tree, "a").runs, 1);
}

TEST_F(Parallels, Parallel_ByDefaultFailsAtTheFirstFailureAndHaltsTheOthers) {
  Tree tree = load(R"(<Parallel> <Counting name="run" running_ticks="-1"/> <Counting name="fail" running_ticks="1" result="FAILURE"/> </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<CountingAction>(tree, "run").halts, 1);
  EXPECT_EQ(node(tree, "run").status(), NodeStatus::IDLE);
}

TEST_F(Parallels, Parallel_SuccessCountReachedHaltsRunningChildren) {
  Tree tree = load(R"(
    <Parallel success_count="1">
      <Counting name="slow" running_ticks="-1"/>
      <Counting name="quick" running_ticks="1"/>
    </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<CountingAction>(tree, "slow").halts, 1);
}

TEST_F(Parallels, Parallel_StopsTickingChildrenOnceTheOutcomeIsKnown) {
  // The thresholds are checked after every child, so later children are not even ticked.
  Tree tree = load(R"(<Parallel success_count="1"> <Stub name="a"/> <Stub name="b"/> </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 0);
}

TEST_F(Parallels, Parallel_FailsWhenFailureCountChildrenFailed) {
  Tree tree = load(R"(
    <Parallel success_count="1" failure_count="2">
      <Stub name="f1" status="FAILURE"/>
      <Counting name="f2" running_ticks="1" result="FAILURE"/>
      <Counting name="run" running_ticks="-1"/>
    </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<CountingAction>(tree, "run").halts, 1);
}

TEST_F(Parallels, Parallel_NegativeCountsAreCountedFromTheNumberOfChildren) {
  // 3 children: success_count -2 means 2, failure_count -1 means 3.
  Tree tree = load(R"(
    <Parallel success_count="-2" failure_count="-1">
      <Stub name="ok"/>
      <Stub name="bad" status="FAILURE"/>
      <Counting name="late" running_ticks="1"/>
    </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Parallels, Parallel_FailsWhenSuccessIsOutOfReach) {
  Tree tree = load(R"(
    <Parallel success_count="2" failure_count="3">
      <Stub name="bad1" status="FAILURE"/>
      <Stub name="bad2" status="FAILURE"/>
      <Counting name="run" running_ticks="-1"/>
    </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<CountingAction>(tree, "run").starts, 0);
}

TEST_F(Parallels, Parallel_SkippedChildrenCountAsSuccessesWithANegativeSuccessCount) {
  Tree tree = load(R"(<Parallel> <Stub _skipIf="true"/> <Stub name="ok"/> </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Parallels, Parallel_AllChildrenSkippedIsSkipped) {
  Tree tree = load(R"(<Parallel success_count="2"> <Stub _skipIf="true"/> <Stub _skipIf="true"/> </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Parallels, Parallel_ThresholdAboveTheNumberOfChildrenIsAnError) {
  Tree too_many_successes = load(R"(<Parallel name="par" success_count="3"> <Stub/> <Stub/> </Parallel>)");
  const std::string error = SERVOTREE_ERROR_OF(too_many_successes.tickOnce());
  EXPECT_TRUE(Contains(error, "'par'"));
  EXPECT_TRUE(Contains(error, "never succeed"));
  Tree too_many_failures = load(R"(<Parallel failure_count="3"> <Stub/> <Stub/> </Parallel>)");
  EXPECT_THROW(too_many_failures.tickOnce(), LogicError);
}

TEST_F(Parallels, Parallel_ReadsThresholdsFromTheBlackboard) {
  Tree tree = load(R"(<Parallel success_count="{needed}"> <Stub/> <Counting running_ticks="-1"/> </Parallel>)");
  tree.rootBlackboard()->set("needed", 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  tree.rootBlackboard()->set("needed", 2);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
}

TEST_F(Parallels, Parallel_HaltHaltsEveryRunningChildAndForgetsCompletedOnes) {
  Tree tree = load(R"(<Parallel> <Stub name="ok"/> <Counting name="a" running_ticks="-1"/> <Counting name="b" running_ticks="-1"/> </Parallel>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "a").halts, 1);
  EXPECT_EQ(node<CountingAction>(tree, "b").halts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "ok").ticks, 2);
}

TEST_F(Parallels, ParallelAll_WaitsForEveryChildBeforeFailing) {
  Tree tree = load(R"(<ParallelAll max_failures="1"> <Stub name="bad" status="FAILURE"/> <Counting name="run" running_ticks="2"/> </ParallelAll>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  auto& run = node<CountingAction>(tree, "run");
  EXPECT_EQ(run.halts, 0);
  EXPECT_EQ(run.runs, 2);
  EXPECT_EQ(node<StubAction>(tree, "bad").ticks, 1);
}

TEST_F(Parallels, ParallelAll_SucceedsWithFewerFailuresThanMaxFailures) {
  Tree tree = load(R"(<ParallelAll max_failures="2"> <Stub status="FAILURE"/> <Stub/> </ParallelAll>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  // The counts start again: a second run gives the same result.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Parallels, ParallelAll_NegativeMaxFailuresIsCountedFromTheNumberOfChildren) {
  Tree one_failure = load(R"(<ParallelAll max_failures="-1"> <Stub status="FAILURE"/> <Stub/> </ParallelAll>)");
  EXPECT_EQ(one_failure.tickOnce(), NodeStatus::SUCCESS);
  Tree all_fail = load(R"(<ParallelAll max_failures="-1"> <Stub status="FAILURE"/> <Stub status="FAILURE"/> </ParallelAll>)");
  EXPECT_EQ(all_fail.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(Parallels, ParallelAll_MaxFailuresAboveTheNumberOfChildrenIsAnError) {
  Tree tree = load(R"(<ParallelAll max_failures="3"> <Stub/> <Stub/> </ParallelAll>)");
  EXPECT_THROW(tree.tickOnce(), LogicError);
}

TEST_F(Parallels, ParallelAll_AllChildrenSkippedIsSkipped) {
  Tree tree = load(R"(<ParallelAll> <Stub _skipIf="true"/> <Stub _skipIf="true"/> </ParallelAll>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Parallels, ParallelAll_HaltHaltsRunningChildren) {
  Tree tree = load(R"(<ParallelAll> <Stub/> <Counting name="run" running_ticks="-1"/> </ParallelAll>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "run").halts, 1);
}

}  // namespace
}  // namespace servotree::bt::testing
