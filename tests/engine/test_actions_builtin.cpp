// Tests of the built-in leaves: AlwaysSuccess, AlwaysFailure, SetBlackboard, UnsetBlackboard,
// Script, ScriptCondition and WasEntryUpdated (Sleep is in test_actions_sleep.cpp).
#include "test_helpers.hpp"

namespace servotree::bt::testing {
namespace {

using Actions = NodeTest;

TEST_F(Actions, AlwaysSuccessAndAlwaysFailure_ReturnTheirStatus) {
  Tree success = load(R"(<AlwaysSuccess/>)");
  EXPECT_EQ(success.tickOnce(), NodeStatus::SUCCESS);
  Tree failure = load(R"(<AlwaysFailure/>)");
  EXPECT_EQ(failure.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(Actions, SetBlackboard_WritesTheTextOfValue) {
  Tree tree = load(R"(<SetBlackboard value="42" output_key="answer"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  auto blackboard = tree.rootBlackboard();
  EXPECT_EQ(blackboard->get<std::string>("answer"), "42");
  EXPECT_EQ(blackboard->get<int>("answer"), 42);
}

TEST_F(Actions, SetBlackboard_CopiesAnEntryWithItsType) {
  auto blackboard = Blackboard::create();
  blackboard->set("source", 2.5);
  Tree tree = load(R"(<SetBlackboard value="{source}" output_key="copy"/>)", blackboard);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  const Any copy = blackboard->getAny("copy");
  EXPECT_TRUE(copy.type() == typeid(double));
  EXPECT_EQ(copy.cast<double>(), 2.5);
}

TEST_F(Actions, SetBlackboard_ConvertsTheTextToTheTypeOfAnExistingEntry) {
  auto blackboard = Blackboard::create();
  blackboard->set("count", 1);
  Tree tree = load(R"(<SetBlackboard value="7" output_key="count"/>)", blackboard);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  const Any count = blackboard->getAny("count");
  EXPECT_TRUE(count.type() == typeid(int));
  EXPECT_EQ(count.cast<int>(), 7);
}

TEST_F(Actions, SetBlackboard_TextThatDoesNotFitTheEntryTypeIsAnErrorNamingTheNode) {
  auto blackboard = Blackboard::create();
  blackboard->set("count", 1);
  Tree tree = load(R"(<SetBlackboard name="set" value="seven" output_key="count"/>)", blackboard);
  const std::string error = SERVOTREE_ERROR_OF(tree.tickOnce());
  EXPECT_TRUE(Contains(error, "'set'"));
  EXPECT_TRUE(Contains(error, "count"));
}

TEST_F(Actions, SetBlackboard_CopyingAMissingEntryIsAnError) {
  Tree tree = load(R"(<SetBlackboard name="set" value="{nowhere}" output_key="copy"/>)");
  tree.rootBlackboard()->unset("nowhere");  // the loader may have declared it
  const std::string error = SERVOTREE_ERROR_OF(tree.tickOnce());
  EXPECT_TRUE(Contains(error, "'set'"));
  EXPECT_TRUE(Contains(error, "nowhere"));
}

TEST_F(Actions, SetBlackboard_CopyingAnEntryWithoutValueFails) {
  auto blackboard = Blackboard::create();
  blackboard->createEntry("declared", TypeInfo::create<int>());
  Tree tree = load(R"(<SetBlackboard value="{declared}" output_key="copy"/>)", blackboard);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(Actions, UnsetBlackboard_RemovesTheEntry) {
  auto blackboard = Blackboard::create();
  blackboard->set("goal", 3);
  Tree tree = load(R"(<Sequence> <UnsetBlackboard key="goal"/> <UnsetBlackboard key="absent"/> </Sequence>)", blackboard);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(blackboard->getEntry("goal"), nullptr);
}

TEST_F(Actions, Script_RunsTheCodeOnTheBlackboardAndSucceeds) {
  Tree tree = load(R"(<Sequence> <Script code="count := 1"/> <Script code="count += 2; label := 'n=' .. count"/> </Sequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("count"), 3);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("label"), "n=3");
}

TEST_F(Actions, Script_InvalidCodeFailsTreeCreationNamingTheNode) {
  const std::string error = SERVOTREE_ERROR_OF(load(R"(<Script name="setup" code="x := := 1"/>)"));
  EXPECT_TRUE(Contains(error, "'setup'"));
  EXPECT_TRUE(Contains(error, "code"));
}

TEST_F(Actions, Script_ErrorWhileRunningNamesTheNode) {
  Tree tree = load(R"(<Script name="use" code="y := undefined_variable + 1"/>)");
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(tree.tickOnce()), "'use'"));
}

TEST_F(Actions, Script_CodeFromTheBlackboardIsParsedWhenItChanges) {
  Tree tree = load(R"(<Script code="{program}"/>)");
  tree.rootBlackboard()->set("program", std::string("x := 1"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("x"), 1);
  tree.rootBlackboard()->set("program", std::string("x := 2"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("x"), 2);
}

TEST_F(Actions, ScriptCondition_SucceedsWhenTheCodeIsTrue) {
  Tree tree = load(R"(<ScriptCondition code="speed > 0.5 && !stopped"/>)");
  tree.rootBlackboard()->set("speed", 1.0);
  tree.rootBlackboard()->set("stopped", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  tree.rootBlackboard()->set("speed", 0.1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(Actions, ScriptCondition_InvalidCodeFailsTreeCreationNamingTheNode) {
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(load(R"(<ScriptCondition name="check" code="a &&"/>)")), "'check'"));
}

TEST_F(Actions, WasEntryUpdated_SucceedsOncePerWrite) {
  Tree tree = load(R"(<WasEntryUpdated entry="{pose}"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // declared, never written
  tree.rootBlackboard()->set("pose", 1.0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  tree.rootBlackboard()->set("pose", 2.0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(Actions, WasEntryUpdated_FailsForAMissingEntry) {
  Tree tree = load(R"(<WasEntryUpdated entry="absent"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(Actions, BuiltinNodes_AreRegisteredUnderBehaviorTreeCppIds) {
  for (const char* id :
       {"Sequence", "AsyncSequence", "SequenceWithMemory", "ReactiveSequence", "Fallback", "AsyncFallback",
        "ReactiveFallback", "Parallel", "ParallelAll", "IfThenElse", "WhileDoElse", "Switch2", "Switch3", "Switch4",
        "Switch5", "Switch6", "TryCatch", "Inverter", "ForceSuccess", "ForceFailure", "Repeat", "RetryUntilSuccessful",
        "KeepRunningUntilFailure", "Timeout", "Delay", "RunOnce", "Precondition", "SkipUnlessUpdated",
        "WaitValueUpdate", "AlwaysSuccess", "AlwaysFailure", "Sleep", "SetBlackboard", "UnsetBlackboard", "Script",
        "ScriptCondition", "WasEntryUpdated"}) {
    EXPECT_EQ(factory.manifests().count(id), 1u) << id;
    const auto& builtin = factory.builtinNodes();
    EXPECT_NE(std::find(builtin.begin(), builtin.end(), id), builtin.end()) << id;
  }
}

TEST_F(Actions, BuiltinNodes_DeclareBehaviorTreeCppPortsAndDefaults) {
  const auto& manifests = factory.manifests();
  auto port = [&](const char* id, const char* name) -> const PortInfo& { return manifests.at(id).ports.at(name); };
  EXPECT_EQ(port("Parallel", "success_count").defaultValue().value_or(""), "-1");
  EXPECT_EQ(port("Parallel", "failure_count").defaultValue().value_or(""), "1");
  EXPECT_EQ(port("ParallelAll", "max_failures").defaultValue().value_or(""), "1");
  EXPECT_EQ(port("RunOnce", "then_skip").defaultValue().value_or(""), "true");
  EXPECT_EQ(port("TryCatch", "catch_on_halt").defaultValue().value_or(""), "false");
  EXPECT_EQ(port("Precondition", "else").defaultValue().value_or(""), "FAILURE");
  EXPECT_FALSE(port("Repeat", "num_cycles").defaultValue());
  EXPECT_TRUE(port("Timeout", "msec").type() == typeid(unsigned));
  EXPECT_TRUE(port("Delay", "delay_msec").type() == typeid(unsigned));
  EXPECT_TRUE(port("Sleep", "msec").type() == typeid(unsigned));
  EXPECT_EQ(port("SetBlackboard", "output_key").direction(), PortDirection::INOUT);
  EXPECT_EQ(port("Switch6", "case_6").direction(), PortDirection::INPUT);
  EXPECT_EQ(manifests.at("Switch3").ports.size(), 4u);
  EXPECT_EQ(manifests.at("Sequence").ports.size(), 0u);
  EXPECT_EQ(manifests.at("ScriptCondition").type, NodeType::Condition);
  EXPECT_EQ(manifests.at("Timeout").type, NodeType::Decorator);
  EXPECT_EQ(manifests.at("Switch2").type, NodeType::Control);
}

}  // namespace
}  // namespace servotree::bt::testing
