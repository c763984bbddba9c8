// Tests of the decorators without timers: Inverter, ForceSuccess, ForceFailure, Repeat,
// RetryUntilSuccessful, KeepRunningUntilFailure, RunOnce, Precondition, SkipUnlessUpdated and
// WaitValueUpdate, as in BehaviorTree.CPP v4.
#include "test_helpers.hpp"

#include "servotree/bt/actions/always_success_node.hpp"
#include "servotree/bt/decorators/repeat_node.hpp"

namespace servotree::bt::testing {
namespace {

using Decorators = NodeTest;

TEST_F(Decorators, Inverter_SwapsSuccessAndFailure) {
  Tree success = load(R"(<Inverter> <AlwaysSuccess/> </Inverter>)");
  EXPECT_EQ(success.tickOnce(), NodeStatus::FAILURE);
  Tree failure = load(R"(<Inverter> <AlwaysFailure/> </Inverter>)");
  EXPECT_EQ(failure.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Decorators, Inverter_PassesRunningAndSkippedThrough) {
  Tree running = load(R"(<Inverter> <Counting running_ticks="1"/> </Inverter>)");
  EXPECT_EQ(running.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(running.tickOnce(), NodeStatus::FAILURE);
  Tree skipped = load(R"(<Inverter> <Stub _skipIf="true"/> </Inverter>)");
  EXPECT_EQ(skipped.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Decorators, Inverter_HaltHaltsTheRunningChild) {
  Tree tree = load(R"(<Inverter> <Counting name="act" running_ticks="-1"/> </Inverter>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "act").halts, 1);
}

TEST_F(Decorators, ForceSuccess_TurnsAFinishedChildIntoSuccess) {
  Tree tree = load(R"(<ForceSuccess> <Counting running_ticks="1" result="FAILURE"/> </ForceSuccess>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  Tree skipped = load(R"(<ForceSuccess> <Stub _skipIf="true"/> </ForceSuccess>)");
  EXPECT_EQ(skipped.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Decorators, ForceFailure_TurnsAFinishedChildIntoFailure) {
  Tree tree = load(R"(<ForceFailure> <Counting running_ticks="1"/> </ForceFailure>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  Tree skipped = load(R"(<ForceFailure> <Stub _skipIf="true"/> </ForceFailure>)");
  EXPECT_EQ(skipped.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Decorators, Repeat_TicksASuccessfulChildNumCyclesTimes) {
  Tree tree = load(R"(<Repeat num_cycles="3"> <Stub name="act"/> </Repeat>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 3);
  // The count starts again for the next run.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 6);
}

TEST_F(Decorators, Repeat_YieldsAndWakesTheTreeBetweenSynchronousCycles) {
  Tree tree = load(R"(<Repeat num_cycles="2"> <Stub name="act"/> </Repeat>)");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 1);
  EXPECT_TRUE(tree.sleep(std::chrono::milliseconds(0)));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST(RepeatOutsideATree, Repeat_LoopsWithinOneTickWhenNothingCanWakeItUp) {
  // A node built by hand belongs to no tree: it cannot ask to be woken up, so (as in
  // BehaviorTree.CPP) the synchronous cycles all run in one tick.
  NodeConfig leaf_config;
  leaf_config.blackboard = Blackboard::create();
  NodeConfig repeat_config = leaf_config;
  repeat_config.input_ports["num_cycles"] = "3";
  AlwaysSuccessNode leaf("leaf", leaf_config);
  RepeatNode repeat("repeat", repeat_config);
  repeat.setChild(&leaf);
  EXPECT_FALSE(repeat.requiresWakeUp());
  EXPECT_EQ(repeat.executeTick(), NodeStatus::SUCCESS);
  EXPECT_EQ(leaf.status(), NodeStatus::IDLE);
}

TEST_F(Decorators, Repeat_FailsAtTheFirstFailure) {
  Tree tree = load(R"(<Repeat num_cycles="5"> <Stub name="act" status="FAILURE"/> </Repeat>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 1);
}

TEST_F(Decorators, Repeat_MinusOneRepeatsForever) {
  Tree tree = load(R"(<Repeat num_cycles="-1"> <Stub name="act"/> </Repeat>)");
  for (int i = 0; i < 50; ++i) ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 50);
}

TEST_F(Decorators, Repeat_CountsCyclesOfAnAsynchronousChild) {
  Tree tree = load(R"(<Repeat num_cycles="2"> <Counting name="act" running_ticks="1"/> </Repeat>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // first cycle done, second started at once
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<CountingAction>(tree, "act").starts, 2);
}

TEST_F(Decorators, Repeat_ReadsNumCyclesFromTheBlackboard) {
  Tree tree = load(R"(<Repeat num_cycles="{n}"> <Stub name="act"/> </Repeat>)");
  tree.rootBlackboard()->set("n", 4);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 4);
}

TEST_F(Decorators, Repeat_UnreadableNumCyclesIsAnErrorNamingNodeAndPort) {
  Tree tree = load(R"(<Repeat name="rep" num_cycles="{n}"> <Stub/> </Repeat>)");
  const std::string error = SERVOTREE_ERROR_OF(tree.tickOnce());
  EXPECT_TRUE(Contains(error, "'rep'"));
  EXPECT_TRUE(Contains(error, "num_cycles"));
}

TEST_F(Decorators, Repeat_SkippedChildSkipsTheRepeat) {
  Tree tree = load(R"(<Repeat num_cycles="3"> <Stub name="act" _skipIf="true"/> </Repeat>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Decorators, Repeat_HaltHaltsTheChildAndRestartsTheCount) {
  Tree tree = load(R"(<Repeat num_cycles="2"> <Counting name="act" running_ticks="1"/> </Repeat>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // in the second cycle
  tree.haltTree();
  auto& act = node<CountingAction>(tree, "act");
  EXPECT_EQ(act.halts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // two full cycles again after the halt
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Decorators, Retry_TicksAFailingChildUpToNumAttemptsTimes) {
  Tree tree = load(R"(<RetryUntilSuccessful num_attempts="3"> <Stub name="act" status="FAILURE"/> </RetryUntilSuccessful>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 3);
}

TEST_F(Decorators, Retry_SucceedsAsSoonAsTheChildSucceeds) {
  int calls = 0;
  factory.registerSimpleAction("FailTwice", [&calls](TreeNode&) {
    return ++calls <= 2 ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
  });
  Tree tree = load(R"(<RetryUntilSuccessful num_attempts="5"> <FailTwice/> </RetryUntilSuccessful>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(calls, 3);
}

TEST_F(Decorators, Retry_YieldsAndWakesTheTreeBetweenSynchronousAttempts) {
  Tree tree = load(R"(<RetryUntilSuccessful num_attempts="2"> <Stub name="act" status="FAILURE"/> </RetryUntilSuccessful>)");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.sleep(std::chrono::milliseconds(0)));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 2);
}

TEST_F(Decorators, Retry_MinusOneRetriesForever) {
  Tree tree = load(R"(<RetryUntilSuccessful num_attempts="-1"> <Stub name="act" status="FAILURE"/> </RetryUntilSuccessful>)");
  for (int i = 0; i < 20; ++i) ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
}

TEST_F(Decorators, Retry_HaltHaltsTheChildAndRestartsTheCount) {
  Tree tree = load(R"(<RetryUntilSuccessful num_attempts="2"> <Counting name="act" running_ticks="1" result="FAILURE"/> </RetryUntilSuccessful>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // second attempt
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "act").halts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(Decorators, KeepRunningUntilFailure_RunsWhileTheChildSucceeds) {
  Tree tree = load(R"(<KeepRunningUntilFailure> <Stub name="act"/> </KeepRunningUntilFailure>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node(tree, "act").status(), NodeStatus::IDLE);  // reset after each success
  node<StubAction>(tree, "act").next = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 3);
}

TEST_F(Decorators, RunOnce_IsSkippedAfterTheChildFinishedOnce) {
  Tree tree = load(R"(<RunOnce> <Counting name="act" running_ticks="1"/> </RunOnce>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(node<CountingAction>(tree, "act").starts, 1);
}

TEST_F(Decorators, RunOnce_WithoutThenSkipRepeatsTheFirstResult) {
  Tree tree = load(R"(<RunOnce then_skip="false"> <Stub name="act" status="FAILURE"/> </RunOnce>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  node<StubAction>(tree, "act").next = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 1);
}

TEST_F(Decorators, Precondition_TicksTheChildWhenTheScriptIsTrue) {
  Tree tree = load(R"(<Precondition if="battery > 0.2"> <Stub name="fly"/> </Precondition>)");
  tree.rootBlackboard()->set("battery", 0.9);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "fly").ticks, 1);
}

TEST_F(Decorators, Precondition_ReturnsElseWithoutTickingTheChildWhenFalse) {
  Tree by_default = load(R"(<Precondition if="false"> <Stub name="fly"/> </Precondition>)");
  EXPECT_EQ(by_default.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(by_default, "fly").ticks, 0);
  Tree skipped = load(R"(<Precondition if="false" else="SKIPPED"> <Stub/> </Precondition>)");
  EXPECT_EQ(skipped.tickOnce(), NodeStatus::SKIPPED);
  Tree success = load(R"(<Precondition if="false" else="SUCCESS"> <Stub/> </Precondition>)");
  EXPECT_EQ(success.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Decorators, Precondition_IsNotCheckedAgainWhileTheChildRuns) {
  Tree tree = load(R"(<Precondition if="go"> <Counting name="act" running_ticks="2"/> </Precondition>)");
  tree.rootBlackboard()->set("go", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.rootBlackboard()->set("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // checked again for the next run
}

TEST_F(Decorators, Precondition_IsCheckedAgainAfterAHalt) {
  // A deliberate difference: BehaviorTree.CPP would skip the check after a halt.
  Tree tree = load(R"(<Precondition if="go"> <Counting name="act" running_ticks="-1"/> </Precondition>)");
  tree.rootBlackboard()->set("go", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "act").halts, 1);
  tree.rootBlackboard()->set("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(Decorators, Precondition_InvalidScriptFailsTreeCreationNamingTheNode) {
  const std::string error = SERVOTREE_ERROR_OF(load(R"(<Precondition name="guard" if="a >"> <Stub/> </Precondition>)"));
  EXPECT_TRUE(Contains(error, "'guard'"));
  EXPECT_TRUE(Contains(error, "if"));
}

TEST_F(Decorators, SkipUnlessUpdated_TicksTheChildOnlyAfterTheEntryWasWritten) {
  Tree tree = load(R"(<SkipUnlessUpdated entry="{goal}"> <Stub name="act"/> </SkipUnlessUpdated>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);  // never written
  tree.rootBlackboard()->set("goal", 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);  // not written since
  tree.rootBlackboard()->set("goal", 1);            // the same value, but a new write
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "act").ticks, 2);
}

TEST_F(Decorators, SkipUnlessUpdated_ResumesARunningChildWithoutCheckingTheEntry) {
  Tree tree = load(R"(<SkipUnlessUpdated entry="goal"> <Counting name="act" running_ticks="2"/> </SkipUnlessUpdated>)");
  tree.rootBlackboard()->set("goal", 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Decorators, SkipUnlessUpdated_HaltHaltsTheRunningChild) {
  // A deliberate difference: BehaviorTree.CPP leaves the child running.
  Tree tree = load(R"(<SkipUnlessUpdated entry="{goal}"> <Counting name="act" running_ticks="-1"/> </SkipUnlessUpdated>)");
  tree.rootBlackboard()->set("goal", 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "act").halts, 1);
}

TEST_F(Decorators, SkipUnlessUpdated_WithoutEntryFailsTreeCreation) {
  const std::string error = SERVOTREE_ERROR_OF(load(R"(<SkipUnlessUpdated name="watch"> <Stub/> </SkipUnlessUpdated>)"));
  EXPECT_TRUE(Contains(error, "'watch'"));
  EXPECT_TRUE(Contains(error, "entry"));
}

TEST_F(Decorators, WaitValueUpdate_IsRunningUntilTheEntryIsWritten) {
  Tree tree = load(R"(<WaitValueUpdate entry="{goal}"> <Stub name="act"/> </WaitValueUpdate>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.rootBlackboard()->set("goal", 3);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

}  // namespace
}  // namespace servotree::bt::testing
