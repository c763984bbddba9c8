// The Tree's scheduler: tickExactlyOnce vs tickOnce wake-up re-ticks, tickWhileRunning's
// sleeping, max ticks, haltTree, and pre/post condition attributes.
#include <gtest/gtest.h>

#include <thread>

#include "servotree/bt/factory.hpp"
#include "tree_test_support.hpp"

using namespace servotree::bt;
using servotree::bt::tree_tests::registerTestNodes;

namespace {

std::string wrap(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">" + body + "</BehaviorTree></root>";
}

int ticksUntilDone(Tree& tree, bool exactly_once) {
  int ticks = 0;
  NodeStatus status = NodeStatus::RUNNING;
  while (status == NodeStatus::RUNNING && ticks < 100) {
    status = exactly_once ? tree.tickExactlyOnce() : tree.tickOnce();
    ++ticks;
  }
  return ticks;
}
}  // namespace

TEST(TreeTicking, TickExactlyOnceReturnsBetweenSynchronousRepeatIterations) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(wrap(R"(<Repeat num_cycles="3"><Script code="n := 1"/></Repeat>)"));
  EXPECT_EQ(ticksUntilDone(tree, true), 3);
}

TEST(TreeTicking, TickOnceRunsSynchronousIterationsInOneCall) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(wrap(R"(<Repeat num_cycles="3"><Script code="n := 1"/></Repeat>)"));
  EXPECT_EQ(ticksUntilDone(tree, false), 1);
}

TEST(TreeTicking, TickWhileRunningSleepsInsteadOfSpinning) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(wrap(R"(<Sleep msec="60"/>)"));
  std::size_t root_ticks = 0;
  auto handle = tree.subscribeToTicks([&](const TreeNode& node, NodeStatus, std::chrono::nanoseconds) {
    if (&node == tree.rootNode()) ++root_ticks;
  });
  // A 60 ms sleep with a 1 s period: the Sleep's timer wakes the tree, so it takes
  // two ticks, not hundreds (busy loop) and not a whole period.
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(1000)), NodeStatus::SUCCESS);
  EXPECT_LE(root_ticks, 3u);
}

TEST(TreeTicking, MaxTicksStopsARunningTree) {
  BehaviorTreeFactory factory;
  registerTestNodes(factory);
  auto tree = factory.createTreeFromText(wrap(R"(<HaltCountingAction name="a" ticks="100"/>)"));
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0), 5), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("a_halts"), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("a_runs"), 4);
}

TEST(TreeTicking, HaltTreeHaltsRunningNodesAndRunsOnHalted) {
  BehaviorTreeFactory factory;
  registerTestNodes(factory);
  auto tree = factory.createTreeFromText(
      wrap(R"(<Sequence><HaltCountingAction name="a" ticks="5" _onHalted="halted := true"/></Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(tree.rootBlackboard()->get<int>("a_halts"), 1);
  EXPECT_TRUE(tree.rootBlackboard()->get<bool>("halted"));
  tree.applyVisitor([](const TreeNode& node) { EXPECT_EQ(node.status(), NodeStatus::IDLE) << node.fullPath(); });
}

TEST(TreeTicking, DestroyingARunningTreeHaltsIt) {
  BehaviorTreeFactory factory;
  registerTestNodes(factory);
  auto bb = Blackboard::create();
  {
    auto tree = factory.createTreeFromText(wrap(R"(<HaltCountingAction name="a" ticks="5"/>)"), bb);
    tree.tickOnce();
  }
  EXPECT_EQ(bb->get<int>("a_halts"), 1);
}

TEST(Conditions, SkipIfSkipsAndLeavesTheNodeIdle) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(wrap(R"(<Sequence><AlwaysFailure _skipIf="true"/><Script code="ran := true"/></Sequence>)"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_TRUE(tree.rootBlackboard()->get<bool>("ran"));
}

TEST(Conditions, AllChildrenSkippedMakesTheSequenceSkipped) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(wrap(R"(<Sequence><AlwaysFailure _skipIf="true"/></Sequence>)"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SKIPPED);
}

TEST(Conditions, FailureIfAndSuccessIfOverrideTheTick) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(wrap(R"(<Sequence>
      <AlwaysSuccess _failureIf="false" _successIf="false"/>
      <AlwaysFailure _successIf="1 == 1"/>
      <Inverter><AlwaysFailure _failureIf="true"/></Inverter>
    </Sequence>)"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
}

TEST(Conditions, PostConditionsRunOnTheResult) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(wrap(R"(<Sequence>
      <AlwaysSuccess _onSuccess="s := 1" _onFailure="f := 1" _post="p := 1"/>
      <ForceSuccess><AlwaysFailure _onSuccess="s2 := 1" _onFailure="f2 := 1" _post="p2 := 1"/></ForceSuccess>
    </Sequence>)"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_TRUE(bb->getEntry("s") && bb->getEntry("p") && !bb->getEntry("f"));
  EXPECT_TRUE(bb->getEntry("f2") && bb->getEntry("p2") && !bb->getEntry("s2"));
}

TEST(Conditions, WhileFalseHaltsTheRunningNode) {
  BehaviorTreeFactory factory;
  registerTestNodes(factory);
  auto tree = factory.createTreeFromText(
      wrap(R"(<Sequence><Script code="go := true"/><HaltCountingAction name="a" ticks="10" _while="go"/></Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.rootBlackboard()->set("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // the skipped last child ends the sequence
  EXPECT_EQ(tree.rootBlackboard()->get<int>("a_halts"), 1);
}

TEST(Conditions, ScriptRuntimeErrorNamesTheNode) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n  <AlwaysSuccess name=\"x\" _skipIf=\"missing_var\"/>\n"
      "</BehaviorTree></root>");
  try {
    tree.tickWhileRunning();
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("<string>:2: node 'x' (AlwaysSuccess) in tree 'T'"), std::string::npos)
        << e.what();
  }
}

TEST(Conditions, AllSkippedControlNodeGoesBackToIdle) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(wrap(R"(<Sequence><AlwaysFailure _skipIf="true"/></Sequence>)"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SKIPPED);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::IDLE);
}

TEST(Conditions, NonBooleanConditionValueNamesNodeAndAttribute) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n  <AlwaysSuccess name=\"x\" _skipIf=\"2\"/>\n"
      "</BehaviorTree></root>");
  try {
    tree.tickWhileRunning();
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("<string>:2: node 'x' (AlwaysSuccess) in tree 'T': _skipIf: "), std::string::npos)
        << e.what();
  }
}
