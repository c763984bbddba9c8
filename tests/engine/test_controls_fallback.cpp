// Tests of Fallback, AsyncFallback and ReactiveFallback, as in BehaviorTree.CPP v4.
#include "test_helpers.hpp"

namespace servotree::bt::testing {
namespace {

using Fallbacks = NodeTest;

TEST_F(Fallbacks, Fallback_SucceedsAtFirstSuccessWithoutTickingLaterChildren) {
  Tree tree = load(R"(<Fallback> <Stub name="a" status="FAILURE"/> <Stub name="b"/> <Stub name="c"/> </Fallback>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
  EXPECT_EQ(node<StubAction>(tree, "c").ticks, 0);
}

TEST_F(Fallbacks, Fallback_FailsWhenAllChildrenFail) {
  Tree tree = load(R"(<Fallback> <AlwaysFailure/> <Stub name="b" status="FAILURE"/> </Fallback>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 2);
}

TEST_F(Fallbacks, Fallback_ResumesRunningChildWithoutTickingEarlierOnes) {
  Tree tree = load(R"(<Fallback> <Stub name="a" status="FAILURE"/> <Counting name="b" running_ticks="1"/> </Fallback>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
}

TEST_F(Fallbacks, Fallback_HaltHaltsRunningChildAndRestartsFromFirst) {
  Tree tree = load(R"(<Fallback> <Stub name="a" status="FAILURE"/> <Counting name="b" running_ticks="-1"/> </Fallback>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "b").halts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 2);
}

TEST_F(Fallbacks, Fallback_SkippedChildrenAreSteppedOverAndAllSkippedIsSkipped) {
  Tree skip_one = load(R"(<Fallback> <Stub _skipIf="true"/> <Stub name="b" status="FAILURE"/> </Fallback>)");
  EXPECT_EQ(skip_one.tickOnce(), NodeStatus::FAILURE);
  Tree skip_all = load(R"(<Fallback> <Stub _skipIf="true"/> <Stub _skipIf="true"/> </Fallback>)");
  EXPECT_EQ(skip_all.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Fallbacks, Fallback_StatusChangesAreThoseOfBehaviorTreeCpp) {
  Tree tree = load(R"(<Fallback name="fb"> <AlwaysFailure name="no"/> <AlwaysSuccess name="yes"/> </Fallback>)");
  StatusRecorder recorder(tree);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(recorder.changes, (std::vector<std::string>{"fb:IDLE->RUNNING", "no:IDLE->FAILURE", "yes:IDLE->SUCCESS", "no:FAILURE->IDLE",
                          "yes:SUCCESS->IDLE", "fb:RUNNING->SUCCESS", "fb:SUCCESS->IDLE"}));
}

TEST_F(Fallbacks, AsyncFallback_YieldsBetweenFailedChildren) {
  Tree tree = load(R"(<AsyncFallback> <Stub name="a" status="FAILURE"/> <Stub name="b"/> </AsyncFallback>)");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
}

TEST_F(Fallbacks, ReactiveFallback_HigherPriorityChildInterruptsRunningOne) {
  Tree tree = load(R"(<ReactiveFallback> <Stub name="goal_reached" status="FAILURE"/> <Counting name="move" running_ticks="-1"/> </ReactiveFallback>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "goal_reached").ticks, 2);
  node<StubAction>(tree, "goal_reached").next = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  auto& move = node<CountingAction>(tree, "move");
  EXPECT_EQ(move.halts, 1);
  EXPECT_EQ(move.status(), NodeStatus::IDLE);
}

TEST_F(Fallbacks, ReactiveFallback_FailsWhenAllFailAndResetsChildren) {
  Tree tree = load(R"(<ReactiveFallback> <Stub name="a" status="FAILURE"/> <Counting name="b" running_ticks="1" result="FAILURE"/> </ReactiveFallback>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node(tree, "a").status(), NodeStatus::IDLE);
  EXPECT_EQ(node(tree, "b").status(), NodeStatus::IDLE);
}

TEST_F(Fallbacks, ReactiveFallback_AllChildrenSkippedIsSkipped) {
  Tree tree = load(R"(<ReactiveFallback> <Stub _skipIf="true"/> <Stub _skipIf="true"/> </ReactiveFallback>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
}

}  // namespace
}  // namespace servotree::bt::testing
