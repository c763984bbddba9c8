// Behaviour that must match BehaviorTree.CPP 4.x where servotree used to differ: numbers given
// as text (literals to SubTree ports arrive as strings), strict bool literals, and literals
// checked against their port types when the tree is built.
#include <gtest/gtest.h>

#include <string>

#include "servotree/bt/factory.hpp"
#include "test_helpers.hpp"

namespace servotree::bt {
namespace {

using testing::Contains;

Tree build(BehaviorTreeFactory& factory, const std::string& trees, Blackboard::Ptr blackboard = Blackboard::create()) {
  return factory.createTreeFromText("<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n" + trees + "</root>\n",
                                    std::move(blackboard));
}

TEST(CompatBtcpp, SubTreeLiteralsTakePartInArithmeticAsNumbers) {
  BehaviorTreeFactory factory;
  auto blackboard = Blackboard::create();
  Tree tree = build(factory,
                    "<BehaviorTree ID=\"Main\"><SubTree ID=\"Child\" count=\"3\" limit=\"2.5\" sum=\"{sum}\" "
                    "neg=\"{neg}\" bits=\"{bits}\"/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"Child\"><Sequence>"
                    "<ScriptCondition code=\"count > 2 &amp;&amp; limit &lt; 3\"/>"
                    "<Script code=\"sum = count * 2 + limit; neg = -count; bits = count | 4\"/>"
                    "</Sequence></BehaviorTree>\n",
                    blackboard);
  blackboard->set("sum", 0.0);
  blackboard->set("neg", 0.0);
  blackboard->set("bits", 0.0);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_DOUBLE_EQ(blackboard->get<double>("sum"), 8.5);
  EXPECT_DOUBLE_EQ(blackboard->get<double>("neg"), -3.0);
  EXPECT_DOUBLE_EQ(blackboard->get<double>("bits"), 7.0);
}

TEST(CompatBtcpp, TwoNumericStringsCompareAsNumbers) {
  BehaviorTreeFactory factory;
  Tree tree = build(factory,
                    "<BehaviorTree ID=\"Main\"><SubTree ID=\"Child\" a=\"10\" b=\"9\"/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"Child\"><ScriptCondition code=\"a > b &amp;&amp; a == '10.0'\"/></BehaviorTree>\n");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
}

TEST(CompatBtcpp, CompoundAssignmentOnNumericTextKeepsText) {
  BehaviorTreeFactory factory;
  auto blackboard = Blackboard::create();
  Tree tree = build(factory,
                    "<BehaviorTree ID=\"Main\"><SubTree ID=\"Child\" count=\"{count}\"/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"Child\"><Script code=\"count += 1; count *= 2\"/></BehaviorTree>\n",
                    blackboard);
  blackboard->set("count", std::string("5"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(blackboard->get<std::string>("count"), "12");
}

TEST(CompatBtcpp, TextThatIsNotANumberStillFailsArithmetic) {
  BehaviorTreeFactory factory;
  Tree tree = build(factory,
                    "<BehaviorTree ID=\"Main\"><SubTree ID=\"Child\" count=\"3 apples\"/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"Child\"><Script code=\"x := count * 2\"/></BehaviorTree>\n");
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(tree.tickWhileRunning()),
                       "'*' cannot combine the string '3 apples' and the integer 2"));
}

TEST(CompatBtcpp, TwoStringsStillJoinWithPlus) {
  BehaviorTreeFactory factory;
  auto blackboard = Blackboard::create();
  Tree tree = build(factory,
                    "<BehaviorTree ID=\"Main\"><SubTree ID=\"Child\" a=\"1\" b=\"2\" out=\"{out}\"/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"Child\"><Script code=\"out := a + b\"/></BehaviorTree>\n",
                    blackboard);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(blackboard->get<std::string>("out"), "12");
}

TEST(CompatBtcpp, IntegerTextBeyondTwoToThe53IsAnErrorInArithmetic) {
  BehaviorTreeFactory factory;
  Tree tree = build(factory,
                    "<BehaviorTree ID=\"Main\"><SubTree ID=\"Child\" n=\"9007199254740993\"/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"Child\"><Script code=\"x := n + 1\"/></BehaviorTree>\n");
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(tree.tickWhileRunning()), "too large to compute with exactly"));
}

TEST(CompatBtcpp, NonBooleanLiteralForABoolPortIsALoadError) {
  BehaviorTreeFactory factory;
  try {
    build(factory,
          "<BehaviorTree ID=\"Main\">\n"
          "  <RunOnce name=\"once\" then_skip=\"perhaps\"><AlwaysSuccess/></RunOnce>\n"
          "</BehaviorTree>\n");
    FAIL() << "expected an error";
  } catch (const TreeLoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(Contains(e.what(), "<string>:3: node 'once' (RunOnce) in tree 'Main', port 'then_skip' (bool): "
                                   "cannot convert 'perhaps' to bool"));
  }
}

TEST(CompatBtcpp, BoolLiteralsAreTheOnesBehaviorTreeCppAccepts) {
  for (const char* text : {"true", "True", "TRUE", "1", "false", "False", "FALSE", "0"}) {
    EXPECT_NO_THROW(convertFromString<bool>(text)) << text;
  }
  for (const char* text : {"perhaps", "yes", "tRUE", "2", ""}) {
    EXPECT_THROW(convertFromString<bool>(text), RuntimeError) << text;
  }
}

TEST(CompatBtcpp, LiteralIsCheckedAgainstThePortTypeWhenTheTreeIsBuilt) {
  BehaviorTreeFactory factory;
  // The tree never ticks: the error comes from building it (what `servotree validate` does).
  const std::string error = SERVOTREE_ERROR_OF(build(factory,
                                                     "<BehaviorTree ID=\"Main\">\n"
                                                     "  <RetryUntilSuccessful num_attempts=\"three\">\n"
                                                     "    <AlwaysSuccess/>\n"
                                                     "  </RetryUntilSuccessful>\n"
                                                     "</BehaviorTree>\n"));
  EXPECT_TRUE(Contains(error, "<string>:3: node 'RetryUntilSuccessful' (RetryUntilSuccessful) in tree 'Main', "
                              "port 'num_attempts' (int): cannot convert 'three' to int"));
}

TEST(CompatBtcpp, BlackboardValuesAreCheckedWhenRead) {
  BehaviorTreeFactory factory;
  auto blackboard = Blackboard::create();
  blackboard->set("n", std::string("three"));
  // Building succeeds: the entry could hold anything by the time the port is read.
  Tree tree = build(factory,
                    "<BehaviorTree ID=\"Main\"><RetryUntilSuccessful num_attempts=\"{n}\"><AlwaysSuccess/>"
                    "</RetryUntilSuccessful></BehaviorTree>\n",
                    blackboard);
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(tree.tickWhileRunning()), "port 'num_attempts'"));
}

TEST(CompatBtcpp, EnumNamesAreAcceptedAsLiteralsOfIntegerPorts) {
  BehaviorTreeFactory factory;
  factory.registerScriptingEnum("THREE", 3);
  EXPECT_NO_THROW(build(factory,
                        "<BehaviorTree ID=\"Main\"><Repeat num_cycles=\"THREE\"><AlwaysSuccess/></Repeat>"
                        "</BehaviorTree>\n"));
}

}  // namespace
}  // namespace servotree::bt
