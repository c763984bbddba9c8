// Loading errors: each names the file and the line of the element at fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "servotree/bt/factory.hpp"

using namespace servotree::bt;

namespace {

/// The message of the TreeLoadError that loading `xml` throws ("" if none).
std::string loadError(const std::string& xml) {
  BehaviorTreeFactory factory;
  try {
    factory.createTreeFromText(xml);
  } catch (const TreeLoadError& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("servotree_test_" + std::to_string(::getpid())) / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(XmlErrors, MalformedXmlNamesTheLine) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\">\n"
      "  <BehaviorTree ID=\"A\">\n"
      "    <Sequence>\n"
      "      <AlwaysSuccess/>\n"
      "    </Fallback>\n"
      "  </BehaviorTree>\n"
      "</root>\n");
  EXPECT_NE(error.find("<string>:5: malformed XML: </Fallback> does not close an open element (<Sequence> from line 3 is still open)"), std::string::npos) << error;
}

TEST(XmlErrors, LineNumbersCountCommentsAndBlankLines) {
  const std::string error = loadError(
      "<?xml version=\"1.0\"?>\n"
      "\n"
      "<!-- a comment\n"
      "     over two lines -->\n"
      "<root BTCPP_format=\"4\">\n"
      "\n"
      "  <BehaviorTree ID=\"A\">\n"
      "    <!-- another -->\n"
      "\n"
      "    <AlwaysSucess/>\n"
      "  </BehaviorTree>\n"
      "</root>\n");
  EXPECT_NE(error.find("<string>:10: unknown node type 'AlwaysSucess' (did you mean 'AlwaysSuccess'"),
            std::string::npos)
      << error;
}

TEST(XmlErrors, UnknownPortIsNamedWithTheNodesPorts) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\">\n"
      "  <BehaviorTree ID=\"A\">\n"
      "    <Repeat num_cycle=\"3\"><AlwaysSuccess/></Repeat>\n"
      "  </BehaviorTree>\n"
      "</root>\n");
  EXPECT_NE(error.find("<string>:3: node 'Repeat' (Repeat) has no port 'num_cycle' (did you mean 'num_cycles'"),
            std::string::npos)
      << error;
}

TEST(XmlErrors, UnknownSpecialAttributeIsAnError) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
      "  <AlwaysSuccess _skipIff=\"true\"/>\n"
      "</BehaviorTree></root>");
  EXPECT_NE(error.find("<string>:2: unknown attribute '_skipIff'"), std::string::npos) << error;
}

TEST(XmlErrors, DuplicateTreeIdNamesBothPlaces) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"A\">\n"
      "  <BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
      "  <BehaviorTree ID=\"A\"><AlwaysFailure/></BehaviorTree>\n"
      "</root>");
  EXPECT_NE(error.find("<string>:3: tree 'A' is defined twice (first at <string>:2)"), std::string::npos) << error;
}

TEST(XmlErrors, SeveralTreesWithoutMainTreeIsAnError) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\">\n"
      "  <BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
      "  <BehaviorTree ID=\"B\"><AlwaysFailure/></BehaviorTree>\n"
      "</root>");
  EXPECT_NE(error.find("<string>:1: the document defines several trees (A, B) but <root> has no main_tree_to_execute"),
            std::string::npos)
      << error;
}

TEST(XmlErrors, MainTreeThatDoesNotExist) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Mian\">\n"
      "  <BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n"
      "</root>");
  EXPECT_NE(error.find("<string>:1: main_tree_to_execute names 'Mian', which is not defined (did you mean 'Main'"),
            std::string::npos)
      << error;
}

TEST(XmlErrors, RecursiveSubtreeIsDetected) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"A\">\n"
      "  <BehaviorTree ID=\"A\"><SubTree ID=\"B\"/></BehaviorTree>\n"
      "  <BehaviorTree ID=\"B\">\n"
      "    <Sequence><SubTree ID=\"A\"/></Sequence>\n"
      "  </BehaviorTree>\n"
      "</root>");
  EXPECT_NE(error.find("<string>:4: recursive SubTree: A -> B -> A"), std::string::npos) << error;
}

TEST(XmlErrors, UnknownSubtreeId) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
      "  <SubTree ID=\"Nope\"/>\n"
      "</BehaviorTree></root>");
  EXPECT_NE(error.find("<string>:2: SubTree ID 'Nope' is not a registered tree"), std::string::npos) << error;
}

TEST(XmlErrors, MissingIncludeNamesTheIncludingFile) {
  const auto file = writeFile("includes_missing.xml",
                              "<root BTCPP_format=\"4\">\n"
                              "  <include path=\"not_there.xml\"/>\n"
                              "  <BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
                              "</root>\n");
  BehaviorTreeFactory factory;
  try {
    factory.registerBehaviorTreeFromFile(file);
    FAIL() << "expected an error";
  } catch (const TreeLoadError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("cannot open included file"), std::string::npos) << e.what();
  }
}

TEST(XmlErrors, IncludeCycleIsDetected) {
  writeFile("cycle_b.xml", "<root BTCPP_format=\"4\">\n<include path=\"cycle_a.xml\"/>\n</root>\n");
  const auto a = writeFile("cycle_a.xml", "<root BTCPP_format=\"4\">\n  <include path=\"cycle_b.xml\"/>\n</root>\n");
  BehaviorTreeFactory factory;
  try {
    factory.registerBehaviorTreeFromFile(a);
    FAIL() << "expected an error";
  } catch (const TreeLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("cycle_b.xml:2: <include path=\"cycle_a.xml\"> includes itself"),
              std::string::npos)
        << e.what();
  }
}

TEST(XmlErrors, DecoratorWithTwoChildren) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
      "  <Inverter>\n    <AlwaysSuccess/>\n    <AlwaysSuccess/>\n  </Inverter>\n"
      "</BehaviorTree></root>");
  EXPECT_NE(error.find("<string>:2: decorator 'Inverter' needs exactly one child, it has 2"), std::string::npos)
      << error;
}

TEST(XmlErrors, LeafWithChildren) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
      "  <AlwaysSuccess><AlwaysFailure/></AlwaysSuccess>\n"
      "</BehaviorTree></root>");
  EXPECT_NE(error.find("<string>:2: 'AlwaysSuccess' is a leaf"), std::string::npos) << error;
}

TEST(XmlErrors, ScriptSyntaxErrorNamesAttributeAndLine) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
      "  <AlwaysSuccess _skipIf=\"x &lt; \"/>\n"
      "</BehaviorTree></root>");
  EXPECT_NE(error.find("<string>:2: _skipIf: script 'x < '"), std::string::npos) << error;
}

TEST(XmlErrors, WrongRootElementAndFormat) {
  EXPECT_NE(loadError("<tree/>").find("<string>:1: the outermost element must be <root>"), std::string::npos);
  EXPECT_NE(loadError("<root BTCPP_format=\"3\"/>").find("BTCPP_format=\"3\" is not supported"), std::string::npos);
}

TEST(XmlErrors, TreeWithoutChildIsAnError) {
  const std::string error = loadError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\"/>\n</root>");
  EXPECT_NE(error.find("<string>:2: <BehaviorTree ID=\"A\"> needs exactly one child element, it has 0"),
            std::string::npos)
      << error;
}

TEST(XmlErrors, OutputPortGivenALiteral) {
  BehaviorTreeFactory factory;
  factory.registerSimpleAction("Produce", [](TreeNode&) { return NodeStatus::SUCCESS; }, {OutputPort<int>("out")});
  try {
    factory.createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n  <Produce out=\"3\"/>\n</BehaviorTree></root>");
    FAIL();
  } catch (const TreeLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("<string>:2: output port 'out' needs a blackboard key"), std::string::npos)
        << e.what();
  }
}

TEST(XmlErrors, FailedDocumentLeavesEarlierTreesRegistered) {
  BehaviorTreeFactory factory;
  factory.registerBehaviorTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Good\"><AlwaysSuccess/></BehaviorTree></root>");
  EXPECT_THROW(factory.registerBehaviorTreeFromText(
                   "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Bad\"><Nope/></BehaviorTree></root>"),
               TreeLoadError);
  EXPECT_EQ(factory.registeredBehaviorTrees(), std::vector<std::string>{"Good"});
}

TEST(XmlErrors, RawLessThanInsideAttributeIsAccepted) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
      "  <Sequence>\n"
      "    <Script code=\"count := 1\"/>\n"
      "    <AlwaysFailure _skipIf=\"count<2\"/>\n"
      "  </Sequence>\n"
      "</BehaviorTree></root>");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
}

TEST(XmlErrors, ExplicitKindMustMatchTheNodeType) {
  const std::string error = loadError(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
      "  <Control ID=\"AlwaysSuccess\"/>\n"
      "</BehaviorTree></root>");
  EXPECT_NE(error.find("<string>:2: <Control ID=\"AlwaysSuccess\">: 'AlwaysSuccess' is an Action node, not Control"),
            std::string::npos)
      << error;
}

TEST(XmlErrors, ControlNodesWithAFixedNumberOfChildrenAreCheckedAtLoad) {
  EXPECT_NE(loadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
                      "  <IfThenElse><AlwaysSuccess/></IfThenElse>\n</BehaviorTree></root>")
                .find("<string>:2: control node 'IfThenElse' needs 2 to 3 children, it has 1"),
            std::string::npos);
  EXPECT_NE(loadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n"
                      "  <Switch2 variable=\"1\" case_1=\"1\" case_2=\"2\"><AlwaysSuccess/><AlwaysSuccess/></Switch2>\n"
                      "</BehaviorTree></root>")
                .find("<string>:2: control node 'Switch2' needs exactly 3 children, it has 2"),
            std::string::npos);
  EXPECT_NE(loadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">\n  <Sequence/>\n</BehaviorTree></root>")
                .find("<string>:2: control node 'Sequence' needs at least 1 child, it has 0"),
            std::string::npos);
}
