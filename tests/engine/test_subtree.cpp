// SubTree instances: their own blackboards, explicit remapping, _autoremap, literals,
// '@' root keys and TreeNodesModel defaults.
#include <gtest/gtest.h>

#include "servotree/bt/factory.hpp"

using namespace servotree::bt;

namespace {
Tree load(BehaviorTreeFactory& factory, const std::string& xml) {
  return factory.createTreeFromText(xml);
}
}  // namespace

TEST(SubTree, RemappedPortsReadAndWriteTheCallersKeys) {
  BehaviorTreeFactory factory;
  auto tree = load(factory, R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="object := 'cube'"/>
      <SubTree ID="Pick" target="{object}" result="{picked}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Pick">
    <Script code="result := 'picked ' .. target; local := 1"/>
  </BehaviorTree>
</root>)");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<std::string>("picked"), "picked cube");
  EXPECT_FALSE(bb->getEntry("local"));
  EXPECT_FALSE(bb->getEntry("result"));
  ASSERT_EQ(tree.subtrees().size(), 2u);
  EXPECT_EQ(tree.subtrees()[1].blackboard->get<int>("local"), 1);
}

TEST(SubTree, LiteralPortsAreSetInTheSubtreeBlackboard) {
  BehaviorTreeFactory factory;
  auto tree = load(factory, R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Child" speed="0.5" out="{speed_seen}"/></BehaviorTree>
  <BehaviorTree ID="Child"><Script code="out := speed"/></BehaviorTree>
</root>)");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("speed_seen"), 0.5);
  EXPECT_FALSE(tree.rootBlackboard()->getEntry("speed"));
}

TEST(SubTree, AutoremapSharesEveryKeyButPrivateOnes) {
  BehaviorTreeFactory factory;
  auto tree = load(factory, R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="n := 1"/>
      <SubTree ID="Child" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Child"><Script code="n += 1; m := n; _hidden := 3"/></BehaviorTree>
</root>)");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<int>("n"), 2);
  EXPECT_EQ(bb->get<int>("m"), 2);
  EXPECT_FALSE(bb->getEntry("_hidden"));
}

TEST(SubTree, WithoutRemappingKeysStayApart) {
  BehaviorTreeFactory factory;
  auto tree = load(factory, R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="n := 1"/>
      <SubTree ID="Child"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Child"><Script code="n := 10; @root_seen := n"/></BehaviorTree>
</root>)");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("root_seen"), 10);
}

TEST(SubTree, EachInstanceHasItsOwnBlackboard) {
  BehaviorTreeFactory factory;
  auto tree = load(factory, R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Child" name="first" v="1" out="{a}"/>
      <SubTree ID="Child" name="second" v="2" out="{b}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Child"><Script code="out := v"/></BehaviorTree>
</root>)");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("a"), "1");
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("b"), "2");
  EXPECT_EQ(tree.subtrees().size(), 3u);
  EXPECT_EQ(tree.subtrees()[1].instance_path, "Sequence/first");
}

TEST(SubTree, TreeNodesModelDefaultsApplyWhenNotRemapped) {
  BehaviorTreeFactory factory;
  auto tree = load(factory, R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Child" result="{r}"/></BehaviorTree>
  <BehaviorTree ID="Child"><Script code="result := gain * 3; stored := target"/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Child">
      <input_port name="gain" type="double" default="0.5">a gain</input_port>
      <input_port name="target" default="{@goal}"/>
      <output_port name="result"/>
    </SubTree>
  </TreeNodesModel>
</root>)");
  tree.rootBlackboard()->set("goal", "box");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("r"), 1.5);
}

TEST(SubTree, PathsNameTheInstance) {
  BehaviorTreeFactory factory;
  auto tree = load(factory, R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence name="job"><SubTree ID="Child" name="grasp"/></Sequence></BehaviorTree>
  <BehaviorTree ID="Child"><AlwaysSuccess name="done"/></BehaviorTree>
</root>)");
  std::vector<std::string> paths;
  tree.applyVisitor([&](const TreeNode& node) { paths.push_back(node.fullPath()); });
  EXPECT_EQ(paths, (std::vector<std::string>{"job", "job/grasp", "job/grasp/done"}));
}
