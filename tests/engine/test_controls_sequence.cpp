// Tests of Sequence, AsyncSequence, ReactiveSequence and SequenceWithMemory: order, failure,
// resuming a RUNNING child, halting, skipped children and wake-ups, as in BehaviorTree.CPP v4.
#include "test_helpers.hpp"

namespace servotree::bt::testing {
namespace {

using Sequences = NodeTest;

TEST_F(Sequences, Sequence_SucceedsWhenAllChildrenSucceed) {
  Tree tree = load(R"(<Sequence> <Stub name="a"/> <Stub name="b"/> </Sequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 1);
}

TEST_F(Sequences, Sequence_FailsAtFirstFailureWithoutTickingLaterChildren) {
  Tree tree = load(R"(<Sequence> <Stub name="a"/> <Stub name="b" status="FAILURE"/> <Stub name="c"/> </Sequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "c").ticks, 0);
  // Failure resets every child: the next run starts from the first one.
  EXPECT_EQ(node(tree, "a").status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 2);
}

TEST_F(Sequences, Sequence_ResumesRunningChildWithoutTickingEarlierOnes) {
  Tree tree = load(R"(<Sequence> <Stub name="a"/> <Counting name="b" running_ticks="2"/> </Sequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
  auto& b = node<CountingAction>(tree, "b");
  EXPECT_EQ(b.starts, 1);
  EXPECT_EQ(b.runs, 2);
}

TEST_F(Sequences, Sequence_HaltHaltsRunningChildAndRestartsFromFirst) {
  Tree tree = load(R"(<Sequence> <Stub name="a"/> <Counting name="b" running_ticks="-1"/> </Sequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  auto& b = node<CountingAction>(tree, "b");
  EXPECT_EQ(b.halts, 1);
  EXPECT_EQ(b.status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 2);
  EXPECT_EQ(b.starts, 2);
}

TEST_F(Sequences, Sequence_SkippedChildrenAreStepedOver) {
  Tree tree = load(R"(<Sequence> <Stub name="a" _skipIf="true"/> <Stub name="b"/> </Sequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 0);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 1);
}

TEST_F(Sequences, Sequence_AllChildrenSkippedIsSkipped) {
  Tree tree = load(R"(<Sequence> <Stub _skipIf="true"/> <Stub _skipIf="true"/> </Sequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Sequences, Sequence_StatusChangesAreThoseOfBehaviorTreeCpp) {
  Tree tree = load(R"(<Sequence name="seq"> <AlwaysSuccess name="ok"/> </Sequence>)");
  StatusRecorder recorder(tree);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  // RUNNING while it ticks its children, children reset before it finishes, root reset last.
  EXPECT_EQ(recorder.changes, (std::vector<std::string>{"seq:IDLE->RUNNING", "ok:IDLE->SUCCESS", "ok:SUCCESS->IDLE",
                                            "seq:RUNNING->SUCCESS", "seq:SUCCESS->IDLE"}));
}

TEST_F(Sequences, Sequence_ChildReturningIdleIsALogicError) {
  Tree tree = load(R"(<Sequence name="seq"> <Stub name="bad" status="IDLE"/> </Sequence>)");
  node<StubAction>(tree, "bad").next = NodeStatus::IDLE;
  try {
    tree.tickOnce();
    FAIL() << "expected a LogicError";
  } catch (const LogicError& e) {
    EXPECT_TRUE(Contains(e.what(), "'seq'"));
    EXPECT_TRUE(Contains(e.what(), "'bad'"));
    EXPECT_TRUE(Contains(e.what(), "IDLE"));
  }
}

TEST_F(Sequences, Sequence_DoesNotYieldBetweenSynchronousChildren) {
  Tree tree = load(R"(<Sequence> <Stub name="a"/> <Stub name="b"/> </Sequence>)");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(Sequences, AsyncSequence_YieldsAndWakesTheTreeBetweenSynchronousChildren) {
  Tree tree = load(R"(<AsyncSequence> <Stub name="a"/> <Stub name="b"/> </AsyncSequence>)");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 0);
  EXPECT_TRUE(tree.sleep(std::chrono::milliseconds(0)));  // the wake-up was emitted
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  // tickOnce() runs the whole sequence, re-ticking at once on each wake-up.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 2);
}

TEST_F(Sequences, ReactiveSequence_TicksEarlierChildrenAgainOnEveryTick) {
  Tree tree = load(R"(<ReactiveSequence> <Stub name="cond"/> <Counting name="act" running_ticks="-1"/> </ReactiveSequence>)");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "cond").ticks, 3);
  auto& act = node<CountingAction>(tree, "act");
  EXPECT_EQ(act.starts, 1);
  EXPECT_EQ(act.runs, 2);
}

TEST_F(Sequences, ReactiveSequence_HaltsRunningChildWhenConditionFails) {
  Tree tree = load(R"(<ReactiveSequence> <Stub name="cond"/> <Counting name="act" running_ticks="-1"/> </ReactiveSequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  node<StubAction>(tree, "cond").next = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  auto& act = node<CountingAction>(tree, "act");
  EXPECT_EQ(act.halts, 1);
  EXPECT_EQ(act.status(), NodeStatus::IDLE);
}

TEST_F(Sequences, ReactiveSequence_HaltsLaterRunningChildWhenAnEarlierOneRuns) {
  Tree tree = load(R"(<ReactiveSequence> <Stub name="first"/> <Counting name="second" running_ticks="-1"/> </ReactiveSequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  node<StubAction>(tree, "first").next = NodeStatus::RUNNING;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<CountingAction>(tree, "second").halts, 1);
  EXPECT_EQ(node(tree, "second").status(), NodeStatus::IDLE);
}

TEST_F(Sequences, ReactiveSequence_SucceedsAndResetsChildrenWhenAllSucceed) {
  Tree tree = load(R"(<ReactiveSequence> <Stub name="cond"/> <Counting name="act" running_ticks="1"/> </ReactiveSequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node(tree, "cond").status(), NodeStatus::IDLE);
  EXPECT_EQ(node(tree, "act").status(), NodeStatus::IDLE);
}

TEST_F(Sequences, ReactiveSequence_SkippedChildIsSkippedAgainOnNextTick) {
  Tree tree = load(R"(
    <ReactiveSequence>
      <Stub name="skipped" _skipIf="true"/>
      <Counting name="act" running_ticks="-1"/>
    </ReactiveSequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "skipped").ticks, 0);
}

TEST_F(Sequences, ReactiveSequence_AllChildrenSkippedIsSkipped) {
  Tree tree = load(R"(<ReactiveSequence> <Stub _skipIf="true"/> <Stub _skipIf="true"/> </ReactiveSequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(Sequences, SequenceWithMemory_ResumesAtTheFailedChildAfterAFailure) {
  Tree tree = load(R"(<SequenceWithMemory> <Stub name="a"/> <Stub name="b" status="FAILURE"/> <Stub name="c"/> </SequenceWithMemory>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  node<StubAction>(tree, "b").next = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);  // not repeated
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 2);
  EXPECT_EQ(node<StubAction>(tree, "c").ticks, 1);
  // After a success it starts from the first child again.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 2);
}

TEST_F(Sequences, SequenceWithMemory_YieldsAndWakesTheTreeBetweenSynchronousChildren) {
  Tree tree = load(R"(<SequenceWithMemory> <Stub name="a"/> <Stub name="b"/> </SequenceWithMemory>)");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 0);
  EXPECT_TRUE(tree.sleep(std::chrono::milliseconds(0)));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
}

TEST_F(Sequences, SequenceWithMemory_HaltKeepsItsPlace) {
  // As in BehaviorTree.CPP: halting does not send it back to the first child.
  Tree tree = load(R"(<SequenceWithMemory> <Stub name="a"/> <Counting name="b" running_ticks="-1"/> </SequenceWithMemory>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  auto& b = node<CountingAction>(tree, "b");
  EXPECT_EQ(b.halts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 1);
  EXPECT_EQ(b.starts, 2);
}

TEST_F(Sequences, SequenceWithMemory_FailureHaltsTheChildrenAfterIt) {
  Tree tree = load(R"(
    <SequenceWithMemory>
      <Stub name="a"/>
      <ReactiveSequence>
        <Stub name="cond"/>
        <Counting name="act" running_ticks="-1"/>
      </ReactiveSequence>
    </SequenceWithMemory>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  node<StubAction>(tree, "cond").next = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<CountingAction>(tree, "act").halts, 1);
}

}  // namespace
}  // namespace servotree::bt::testing
