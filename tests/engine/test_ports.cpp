// Ports: literals converted to the declared type, defaults, blackboard references, and the
// errors that name the node, the port and the tree.
#include <gtest/gtest.h>

#include "servotree/bt/factory.hpp"

using namespace servotree::bt;

namespace {

struct Pose2D {
  double x = 0, y = 0;
};

enum class Color { Red = 1, Green = 2 };

}  // namespace

template <>
Pose2D servotree::bt::convertFromString<Pose2D>(std::string_view text) {
  const auto parts = splitString(text, ';');
  if (parts.size() != 2) throw RuntimeError("a Pose2D is written 'x;y', got '" + std::string(text) + "'");
  return {convertFromString<double>(parts[0]), convertFromString<double>(parts[1])};
}

namespace {

/// Reads every port it has into the blackboard as text, so tests can see what it read.
class ReadPorts : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() {
    return {InputPort<int>("count", 7, "an int with a default"),
            InputPort<double>("ratio", "a double"),
            InputPort<bool>("flag", false, "a bool"),
            InputPort<std::string>("label", "a string"),
            InputPort<std::vector<double>>("values", "a vector"),
            InputPort<Pose2D>("pose", "a user type"),
            InputPort<Color>("color", "an enum"),
            OutputPort<int>("doubled", "{doubled}", "count * 2")};
  }

 protected:
  NodeStatus tick() override {
    auto& bb = *config().blackboard;
    bb.set("read_count", getInputOrThrow<int>("count"));
    if (auto ratio = getInput<double>("ratio")) bb.set("read_ratio", *ratio);
    bb.set("read_flag", getInputOrThrow<bool>("flag"));
    if (auto label = getInput<std::string>("label")) bb.set("read_label", *label);
    if (auto values = getInput<std::vector<double>>("values")) bb.set("read_values_size", int(values->size()));
    if (auto pose = getInput<Pose2D>("pose")) bb.set("read_pose_y", pose->y);
    if (auto color = getInput<Color>("color")) bb.set("read_color", int(*color));
    auto written = setOutput("doubled", getInputOrThrow<int>("count") * 2);
    if (!written) throw RuntimeError(written.error());
    return NodeStatus::SUCCESS;
  }
};

Tree makeTree(BehaviorTreeFactory& factory, const std::string& node_xml) {
  factory.registerNodeType<ReadPorts>("ReadPorts");
  factory.registerScriptingEnums<Color>({{"RED", Color::Red}, {"GREEN", Color::Green}});
  return factory.createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Ports\">\n" + node_xml +
                                    "\n</BehaviorTree></root>");
}

}  // namespace

TEST(Ports, LiteralsAreConvertedToTheDeclaredType) {
  BehaviorTreeFactory factory;
  auto tree = makeTree(factory,
                       "<ReadPorts count=\"3\" ratio=\"0.25\" flag=\"true\" label=\"hi\" values=\"1;2.5;3\" "
                       "pose=\"1;-2\" color=\"GREEN\"/>");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<int>("read_count"), 3);
  EXPECT_DOUBLE_EQ(bb->get<double>("read_ratio"), 0.25);
  EXPECT_TRUE(bb->get<bool>("read_flag"));
  EXPECT_EQ(bb->get<std::string>("read_label"), "hi");
  EXPECT_EQ(bb->get<int>("read_values_size"), 3);
  EXPECT_DOUBLE_EQ(bb->get<double>("read_pose_y"), -2.0);
  EXPECT_EQ(bb->get<int>("read_color"), 2);
  EXPECT_EQ(bb->get<int>("doubled"), 6);
}

TEST(Ports, DefaultIsUsedWhenThePortIsAbsent) {
  BehaviorTreeFactory factory;
  auto tree = makeTree(factory, "<ReadPorts/>");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("read_count"), 7);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("doubled"), 14);
  EXPECT_FALSE(tree.rootBlackboard()->getEntry("read_ratio"));
}

TEST(Ports, BlackboardReferencesAreFollowed) {
  BehaviorTreeFactory factory;
  auto tree = makeTree(factory, "<Sequence><Script code=\"n := 5; p := '3;4'\"/><ReadPorts count=\"{n}\" pose=\"{p}\" doubled=\"{@out}\"/></Sequence>");
  ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("read_count"), 5);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("read_pose_y"), 4.0);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("out"), 10);
}

// As in BehaviorTree.CPP, a literal that cannot become the port's type fails when the tree is
// built (so `servotree validate` finds it), not at the first tick.
TEST(Ports, BadLiteralIsALoadErrorNamingNodePortTreeAndLine) {
  BehaviorTreeFactory factory;
  try {
    makeTree(factory, "<ReadPorts name=\"reader\" count=\"three\"/>");
    FAIL() << "expected an error";
  } catch (const TreeLoadError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("<string>:2: node 'reader' (ReadPorts) in tree 'Ports', port 'count' (int): cannot convert "
                           "'three' to int"),
              std::string::npos)
        << message;
  }
}

TEST(Ports, UnreadableBlackboardValueIsAnError) {
  BehaviorTreeFactory factory;
  factory.registerNodeType<ReadPorts>("ReadPorts");
  auto bb = Blackboard::create();
  bb->set("n", "2.5");  // untyped text, as --set or SetBlackboard write it
  auto tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Ports\"><ReadPorts count=\"{n}\"/></BehaviorTree></root>", bb);
  try {
    tree.tickWhileRunning();
    FAIL() << "expected an error";
  } catch (const RuntimeError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("port 'count': blackboard entry 'n': cannot convert '2.5' to int"), std::string::npos)
        << message;
  }
}

TEST(Ports, MissingBlackboardEntryIsAnError) {
  BehaviorTreeFactory factory;
  auto tree = makeTree(factory, "<ReadPorts count=\"{nothing}\"/>");
  try {
    tree.tickWhileRunning();
    FAIL() << "expected an error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("port 'count': blackboard entry 'nothing' has no value yet"), std::string::npos)
        << e.what();
  }
}

TEST(Ports, MandatoryPortWithoutValueNamesThePort) {
  BehaviorTreeFactory factory;
  factory.registerSimpleAction(
      "NeedsGoal",
      [](TreeNode& self) {
        self.getInputOrThrow<double>("goal");
        return NodeStatus::SUCCESS;
      },
      {InputPort<double>("goal", "required")});
  auto tree = factory.createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><NeedsGoal/></BehaviorTree></root>");
  try {
    tree.tickWhileRunning();
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("node 'NeedsGoal' (NeedsGoal) in tree 'T', port 'goal': has no value and no default"),
              std::string::npos)
        << e.what();
  }
}

TEST(Ports, ConflictingTypesOnOneKeyFailAtLoad) {
  BehaviorTreeFactory factory;
  factory.registerSimpleAction("WriteInt", [](TreeNode&) { return NodeStatus::SUCCESS; }, {OutputPort<int>("out")});
  factory.registerSimpleAction("ReadPose", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {InputPort<std::vector<int>>("in")});
  try {
    factory.createTreeFromText(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Sequence>\n"
        "  <WriteInt out=\"{k}\"/>\n"
        "  <ReadPose in=\"{k}\"/>\n"
        "</Sequence></BehaviorTree></root>");
    FAIL();
  } catch (const TreeLoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("port 'in' has type std::vector<int>, but blackboard entry 'k' is used elsewhere with type int"),
              std::string::npos)
        << e.what();
  }
}

TEST(Ports, ConversionHelpers) {
  EXPECT_EQ(convertFromString<int>("0x1F"), 31);
  EXPECT_EQ(convertFromString<int>("-12"), -12);
  EXPECT_THROW(convertFromString<unsigned>("-1"), RuntimeError);
  EXPECT_THROW(convertFromString<int>("99999999999"), RuntimeError);
  EXPECT_THROW(convertFromString<int>("12abc"), RuntimeError);
  EXPECT_DOUBLE_EQ(convertFromString<double>("2e-3"), 0.002);
  EXPECT_THROW(convertFromString<double>("two"), RuntimeError);
  EXPECT_EQ(convertFromString<std::vector<std::string>>("a; b ;c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(convertFromString<std::vector<int>>("").empty());
  EXPECT_EQ(convertFromString<NodeStatus>("FAILURE"), NodeStatus::FAILURE);
  EXPECT_TRUE(isIntegerLiteral("42"));
  EXPECT_FALSE(isIntegerLiteral("4.2"));
  EXPECT_TRUE(isRealLiteral("4.2"));
  EXPECT_TRUE(isRealLiteral("1e5"));
  EXPECT_FALSE(isRealLiteral("abc"));
}
