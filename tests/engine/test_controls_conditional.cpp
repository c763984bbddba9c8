// Tests of the branching controls: IfThenElse, WhileDoElse and Switch2..Switch6, as in
// BehaviorTree.CPP v4 (which branch runs, when the condition is checked again, halting).
#include "test_helpers.hpp"

#include "servotree/bt/controls/switch_node.hpp"

namespace servotree::bt::testing {
namespace {

using Conditionals = NodeTest;

TEST_F(Conditionals, IfThenElse_RunsThenBranchWhenConditionSucceeds) {
  Tree tree = load(R"(<IfThenElse> <AlwaysSuccess/> <Stub name="then"/> <Stub name="else"/> </IfThenElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "then").ticks, 1);
  EXPECT_EQ(node<StubAction>(tree, "else").ticks, 0);
}

TEST_F(Conditionals, IfThenElse_RunsElseBranchWhenConditionFails) {
  Tree tree = load(R"(<IfThenElse> <AlwaysFailure/> <Stub name="then"/> <Stub name="else" status="FAILURE"/> </IfThenElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "then").ticks, 0);
  EXPECT_EQ(node<StubAction>(tree, "else").ticks, 1);
}

TEST_F(Conditionals, IfThenElse_WithoutElseFailsWhenConditionFails) {
  Tree tree = load(R"(<IfThenElse> <AlwaysFailure/> <Stub name="then"/> </IfThenElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "then").ticks, 0);
}

TEST_F(Conditionals, IfThenElse_DoesNotCheckConditionAgainWhileBranchRuns) {
  Tree tree = load(R"(<IfThenElse> <Stub name="cond"/> <Counting name="then" running_ticks="2"/> </IfThenElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  node<StubAction>(tree, "cond").next = NodeStatus::FAILURE;  // ignored until the branch ends
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "cond").ticks, 1);
}

TEST_F(Conditionals, IfThenElse_WaitsForARunningCondition) {
  Tree tree = load(R"(<IfThenElse> <Counting name="cond" running_ticks="1"/> <Stub name="then"/> </IfThenElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "then").ticks, 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Conditionals, IfThenElse_HaltHaltsTheRunningBranchAndStartsAgainWithTheCondition) {
  Tree tree = load(R"(<IfThenElse> <Stub name="cond"/> <Counting name="then" running_ticks="-1"/> </IfThenElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<CountingAction>(tree, "then").halts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "cond").ticks, 2);
}

TEST_F(Conditionals, IfThenElse_WrongNumberOfChildrenFailsAtLoad) {
  try {
    load(R"(<IfThenElse name="ite"> <AlwaysSuccess/> </IfThenElse>)");
    FAIL() << "expected a load error";
  } catch (const TreeLoadError& e) {
    EXPECT_TRUE(Contains(e.what(), "'IfThenElse' needs 2 to 3 children, it has 1")) << e.what();
  }
  EXPECT_THROW(load(R"(<IfThenElse> <AlwaysSuccess/> <Stub/> <Stub/> <Stub/> </IfThenElse>)"), TreeLoadError);
}

TEST_F(Conditionals, IfThenElse_SkippedConditionIsALogicError) {
  Tree tree = load(R"(<IfThenElse> <Stub _skipIf="true"/> <Stub/> </IfThenElse>)");
  EXPECT_THROW(tree.tickOnce(), LogicError);
}

TEST_F(Conditionals, WhileDoElse_ChecksConditionOnEveryTick) {
  Tree tree = load(R"(<WhileDoElse> <Stub name="cond"/> <Counting name="do" running_ticks="-1"/> <Stub name="else"/> </WhileDoElse>)");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<StubAction>(tree, "cond").ticks, 3);
  EXPECT_EQ(node<CountingAction>(tree, "do").starts, 1);
}

TEST_F(Conditionals, WhileDoElse_HaltsTheDoBranchWhenConditionFails) {
  Tree tree = load(R"(
    <WhileDoElse>
      <Stub name="cond"/>
      <Counting name="do" running_ticks="-1"/>
      <Counting name="else" running_ticks="-1"/>
    </WhileDoElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  node<StubAction>(tree, "cond").next = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<CountingAction>(tree, "do").halts, 1);
  EXPECT_EQ(node<CountingAction>(tree, "else").starts, 1);
  // And back: the else branch is halted.
  node<StubAction>(tree, "cond").next = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<CountingAction>(tree, "else").halts, 1);
  EXPECT_EQ(node<CountingAction>(tree, "do").starts, 2);
}

TEST_F(Conditionals, WhileDoElse_WithoutElseFailsWhenConditionFails) {
  Tree tree = load(R"(<WhileDoElse> <AlwaysFailure/> <Stub name="do"/> </WhileDoElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node<StubAction>(tree, "do").ticks, 0);
}

TEST_F(Conditionals, WhileDoElse_ReturnsWhatTheBranchReturnsAndResetsChildren) {
  Tree tree = load(R"(<WhileDoElse> <AlwaysSuccess/> <Stub name="do" status="FAILURE"/> <Stub/> </WhileDoElse>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(node(tree, "do").status(), NodeStatus::IDLE);
}

TEST_F(Conditionals, WhileDoElse_WrongNumberOfChildrenFailsAtLoad) {
  EXPECT_THROW(load(R"(<WhileDoElse> <AlwaysSuccess/> </WhileDoElse>)"), TreeLoadError);
}

TEST_F(Conditionals, Switch_TicksTheChildOfTheMatchingCase) {
  Tree tree = load(R"(
    <Switch3 variable="{mode}" case_1="1" case_2="42" case_3="666">
      <Stub name="one"/> <Stub name="forty_two"/> <Stub name="many"/> <Stub name="default"/>
    </Switch3>)");
  tree.rootBlackboard()->set("mode", std::string("42"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "forty_two").ticks, 1);
  EXPECT_EQ(node<StubAction>(tree, "one").ticks + node<StubAction>(tree, "default").ticks, 0);
}

TEST_F(Conditionals, Switch_TicksTheDefaultWhenNoCaseMatchesOrTheVariableIsUnset) {
  Tree tree = load(R"(<Switch2 variable="{mode}" case_1="a" case_2="b"> <Stub name="a"/> <Stub name="b"/> <Stub name="default"/> </Switch2>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // {mode} has no value yet
  tree.rootBlackboard()->set("mode", std::string("c"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "default").ticks, 2);
}

TEST_F(Conditionals, Switch_ComparesNumbersByValue) {
  const std::string body = R"(
    <Switch2 variable="{x}" case_1="7" case_2="2.50">
      <Stub name="seven"/> <Stub name="two_and_a_half"/> <Stub name="default"/>
    </Switch2>)";
  auto integers = Blackboard::create();
  integers->set("x", 7);  // an int in the blackboard, "7" in the XML
  Tree tree = load(body, integers);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "seven").ticks, 1);
  auto reals = Blackboard::create();
  reals->set("x", 2.5);
  Tree real_tree = load(body, reals);
  EXPECT_EQ(real_tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(real_tree, "two_and_a_half").ticks, 1);
}

TEST_F(Conditionals, Switch_MatchesANumberWrittenByAScript) {
  Tree tree = load(R"(
    <Sequence>
      <Script code="mode := 42"/>
      <Switch2 variable="{mode}" case_1="1" case_2="42"> <Stub name="one"/> <Stub name="forty_two"/> <Stub/> </Switch2>
    </Sequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "forty_two").ticks, 1);
}

TEST_F(Conditionals, Switch_MatchesRegisteredEnumNames) {
  factory.registerScriptingEnum("RED", 1);
  factory.registerScriptingEnum("BLUE", 2);
  const std::string body = R"(
    <Switch2 variable="{colour}" case_1="RED" case_2="2">
      <Stub name="red"/> <Stub name="blue"/> <Stub name="default"/>
    </Switch2>)";
  Tree tree = load(body);
  tree.rootBlackboard()->set("colour", std::string("BLUE"));  // a name in the blackboard, a number in the XML
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "blue").ticks, 1);
  auto numbers = Blackboard::create();
  numbers->set("colour", 1);  // a number in the blackboard, a name in the XML
  Tree number_tree = load(body, numbers);
  EXPECT_EQ(number_tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(number_tree, "red").ticks, 1);
}

TEST_F(Conditionals, Switch_ReadsCaseValuesFromTheBlackboard) {
  Tree tree = load(R"(<Switch2 variable="{mode}" case_1="{first}" case_2="b"> <Stub name="a"/> <Stub name="b"/> <Stub/> </Switch2>)");
  auto blackboard = tree.rootBlackboard();
  blackboard->set("mode", std::string("x"));
  blackboard->set("first", std::string("x"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  blackboard->set("first", std::string("y"));
  blackboard->set("mode", std::string("y"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(node<StubAction>(tree, "a").ticks, 2);
  EXPECT_EQ(node<StubAction>(tree, "b").ticks, 0);
}

TEST_F(Conditionals, Switch_HaltsTheRunningBranchWhenTheCaseChanges) {
  Tree tree = load(R"(
    <Switch2 variable="{mode}" case_1="a" case_2="b">
      <Counting name="a" running_ticks="-1"/> <Counting name="b" running_ticks="-1"/> <Stub name="default"/>
    </Switch2>)");
  tree.rootBlackboard()->set("mode", std::string("a"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.rootBlackboard()->set("mode", std::string("b"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(node<CountingAction>(tree, "a").halts, 1);
  EXPECT_EQ(node<CountingAction>(tree, "b").starts, 1);
}

TEST_F(Conditionals, Switch_WrongNumberOfChildrenFailsAtLoad) {
  try {
    load(R"(<Switch2 name="sw" variable="a" case_1="a" case_2="b"> <Stub/> <Stub/> </Switch2>)");
    FAIL() << "expected a load error";
  } catch (const TreeLoadError& e) {
    EXPECT_TRUE(Contains(e.what(), "'Switch2' needs exactly 3 children, it has 2")) << e.what();
  }
}

TEST(SwitchValues, MatchAsTextIntegersEnumsOrRealsWithinFloatEpsilon) {
  const EnumsTable enums{{"RED", 1}};
  EXPECT_TRUE(switchValuesMatch("abc", "abc", nullptr));
  EXPECT_FALSE(switchValuesMatch("abc", "abd", nullptr));
  EXPECT_TRUE(switchValuesMatch("042", "42", nullptr));
  EXPECT_TRUE(switchValuesMatch("RED", "1", &enums));
  EXPECT_FALSE(switchValuesMatch("RED", "1", nullptr));
  EXPECT_TRUE(switchValuesMatch("0.1", "0.10000001", nullptr));
  EXPECT_FALSE(switchValuesMatch("0.1", "0.1001", nullptr));
  // A deliberate difference from BehaviorTree.CPP, which reads "1.5" as the integer 1.
  EXPECT_FALSE(switchValuesMatch("1.5", "1", nullptr));
  EXPECT_FALSE(switchValuesMatch("42abc", "42", nullptr));
}

}  // namespace
}  // namespace servotree::bt::testing
