// The factory: registering node types and lambdas, plugins, the node model for Groot2.
#include <gtest/gtest.h>

#include "servotree/bt/factory.hpp"

using namespace servotree::bt;

namespace {
std::string examplePlugin() { return std::string(SERVOTREE_BINARY_DIR) + "/lib/libcustom_nodes.so"; }
}  // namespace

TEST(Factory, RegistersBuiltinsUnderBtCppIds) {
  BehaviorTreeFactory factory;
  for (const char* id : {"Sequence", "ReactiveSequence", "SequenceWithMemory", "Fallback", "ReactiveFallback",
                         "Parallel", "ParallelAll", "IfThenElse", "WhileDoElse", "Switch2", "Switch6", "Inverter",
                         "ForceSuccess", "ForceFailure", "Repeat", "RetryUntilSuccessful", "KeepRunningUntilFailure",
                         "Timeout", "Delay", "RunOnce", "Precondition", "SubTree", "AlwaysSuccess", "AlwaysFailure",
                         "Sleep", "SetBlackboard", "UnsetBlackboard", "Script", "ScriptCondition"}) {
    EXPECT_TRUE(factory.manifests().count(id)) << id;
  }
}

TEST(Factory, DuplicateIdIsRejected) {
  BehaviorTreeFactory factory;
  EXPECT_THROW(factory.registerSimpleAction("Sequence", [](TreeNode&) { return NodeStatus::SUCCESS; }), LogicError);
}

TEST(Factory, SimpleActionAndConditionFromLambdas) {
  BehaviorTreeFactory factory;
  int calls = 0;
  factory.registerSimpleAction("Bump", [&](TreeNode&) {
    ++calls;
    return NodeStatus::SUCCESS;
  });
  factory.registerSimpleCondition(
      "IsBig", [](TreeNode& self) { return self.getInputOrThrow<int>("v") > 10 ? NodeStatus::SUCCESS : NodeStatus::FAILURE; },
      {InputPort<int>("v")});
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence><Bump/><Inverter><IsBig v="3"/></Inverter><Bump/></Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(factory.manifests().at("IsBig").type, NodeType::Condition);
}

TEST(Factory, PluginRegistersItsNodes) {
  BehaviorTreeFactory factory;
  factory.registerFromPlugin(examplePlugin());
  ASSERT_TRUE(factory.manifests().count("CountTo"));
  EXPECT_EQ(factory.manifests().at("CountTo").type, NodeType::Action);
  EXPECT_EQ(factory.manifests().at("IsAbove").type, NodeType::Condition);
  auto tree = factory.createTreeFromFile(std::string(SERVOTREE_SOURCE_DIR) + "/examples/custom_node/count.xml");
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 4);
}

TEST(Factory, LoadingAPluginTwiceIsHarmless) {
  BehaviorTreeFactory factory;
  factory.registerFromPlugin(examplePlugin());
  EXPECT_NO_THROW(factory.registerFromPlugin(examplePlugin()));
}

TEST(Factory, BadPluginsGiveClearErrors) {
  BehaviorTreeFactory factory;
  try {
    factory.registerFromPlugin("/nonexistent/libnothing.so");
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("file not found"), std::string::npos);
  }
  try {
    // The engine library itself loads fine but has no entry point.
    factory.registerFromPlugin(std::string(SERVOTREE_BINARY_DIR) + "/lib/libservotree_engine.so");
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("no entry point servotree_register_nodes"), std::string::npos) << e.what();
  }
}

TEST(Factory, TreeNodesModelListsPortsForGroot) {
  BehaviorTreeFactory factory;
  factory.registerFromPlugin(examplePlugin());
  const std::string xml = factory.writeTreeNodesModelXML();
  EXPECT_NE(xml.find("<root BTCPP_format=\"4\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Action ID=\"CountTo\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<input_port name=\"target\" type=\"int\" default=\"3\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<output_port name=\"count\" type=\"int\" default=\"{count}\">"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("ID=\"Sequence\""), std::string::npos);
  EXPECT_NE(factory.writeTreeNodesModelXML(true).find("<Control ID=\"Sequence\""), std::string::npos);
}

TEST(Factory, ExplicitKindSyntaxIsAccepted) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Control ID="Sequence"><Action ID="AlwaysSuccess"/></Control></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
}

TEST(Factory, CreateTreeFromTextCanLoadTheSameTextTwice) {
  BehaviorTreeFactory factory;
  const std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree></root>)";
  EXPECT_EQ(factory.createTreeFromText(xml).tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(factory.createTreeFromText(xml).tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_TRUE(factory.registeredBehaviorTrees().empty());
}
