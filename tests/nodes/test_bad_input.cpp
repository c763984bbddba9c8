// Invalid configuration is an exception (the command line exits 2) whose message names the node
// (describe(): file, line, name, type, tree) and what is wrong; it is found before the robot
// observes or moves.
#include <gtest/gtest.h>

#include "nodes_test_util.hpp"

using namespace servotree;
using nodes::test::blankDemo;
using nodes::test::Rig;
using nodes::test::treeXml;

namespace {

servo::DemoSet blankPool() {
  return servo::DemoSet::fromDemonstrations(
      {blankDemo("square_0", "square", {"grasp", "insert"}), blankDemo("circle_0", "circle", {"grasp"})});
}

// The message of the exception ticking `node_xml` throws; fails the test when none is thrown.
std::string errorOf(Rig& rig, const std::string& node_xml) {
  bt::Tree tree = rig.factory->createTreeFromText(treeXml(node_xml));
  try {
    tree.tickWhileRunning(std::chrono::milliseconds(0));
  } catch (const bt::RuntimeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no bt::RuntimeError from " << node_xml;
  return {};
}

void expectNamesNodeAnd(const std::string& message, const std::string& node, const std::string& problem) {
  EXPECT_NE(message.find("node '" + node + "'"), std::string::npos) << message;
  EXPECT_NE(message.find(problem), std::string::npos) << message;
}

}  // namespace

TEST(TaskNodesBadInput, SelectDemoUnknownDistanceNamesTheNodeAndTheDistance) {
  Rig rig(blankPool(), 0, false);
  const std::string m = errorOf(rig, R"(<SelectDemo name="pick" distance="nearest"/>)");
  expectNamesNodeAnd(m, "pick", "unknown selection distance 'nearest'");
  EXPECT_NE(m.find("(SelectDemo)"), std::string::npos) << m;
  EXPECT_EQ(rig.context->selections, 0u) << "nothing was selected";
}

TEST(TaskNodesBadInput, SelectDemoLearnedWithoutItsWeightFileNamesTheFile) {
  Rig rig(blankPool(), 0, false);
  expectNamesNodeAnd(errorOf(rig, R"(<SelectDemo name="pick" distance="learned" weights="no/such/selector.mlp"/>)"),
                     "pick", "weight file 'no/such/selector.mlp' not found");
}

TEST(TaskNodesBadInput, SelectDemoFilterThePoolCannotSatisfyNamesWhatIsMissing) {
  Rig rig(blankPool(), 0, false);
  expectNamesNodeAnd(errorOf(rig, R"(<SelectDemo name="pick" objects="hexagon"/>)"), "pick", "object 'hexagon'");
  expectNamesNodeAnd(errorOf(rig, R"(<SelectDemo name="pick" demos="square_9"/>)"), "pick", "name 'square_9'");
  expectNamesNodeAnd(errorOf(rig, R"(<SelectDemo name="pick" part="stack"/>)"), "pick", "part 'stack'");
}

TEST(TaskNodesBadInput, EmptyPoolIsInvalidForEveryNodeThatNeedsDemos) {
  Rig rig(servo::DemoSet(), 0, false);
  expectNamesNodeAnd(errorOf(rig, R"(<SelectDemo name="pick"/>)"), "pick", "pool is empty");
  expectNamesNodeAnd(errorOf(rig, R"(<AnyDemoMatches name="left"/>)"), "left", "pool is empty");
  expectNamesNodeAnd(errorOf(rig, R"(<ServoToFrame name="reach" demo="square_0"/>)"), "reach", "pool is empty");
  expectNamesNodeAnd(errorOf(rig, R"(<GoHome name="home"/>)"), "home", "pool is empty");
}

TEST(TaskNodesBadInput, ServoToFrameUnknownDemoNamesTheDemoAndThePool) {
  Rig rig(blankPool(), 0, false);
  const std::string m = errorOf(rig, R"(<ServoToFrame name="reach" demo="triangle_4"/>)");
  expectNamesNodeAnd(m, "reach", "unknown demo 'triangle_4'");
  EXPECT_NE(m.find("square_0, circle_0"), std::string::npos) << m;
}

TEST(TaskNodesBadInput, PartTheDemoLacksNamesThePartAndTheDemosParts) {
  Rig rig(blankPool(), 0, false);
  const std::string m = errorOf(rig, R"(<ServoToFrame name="reach" demo="circle_0" part="insert"/>)");
  expectNamesNodeAnd(m, "reach", "demo 'circle_0' has no part 'insert' (its parts: grasp)");
  expectNamesNodeAnd(errorOf(rig, R"(<Insert name="place" demo="circle_0"/>)"), "place",
                     "demo 'circle_0' has no part 'insert'");
}

TEST(TaskNodesBadInput, MissingDemoPortIsInvalid) {
  Rig rig(blankPool(), 0, false);
  expectNamesNodeAnd(errorOf(rig, R"(<ServoToFrame name="reach"/>)"), "reach", "demo");
}

TEST(TaskNodesBadInput, ContextWithoutRobotIsInvalid) {
  Rig rig(blankPool(), 0, false);
  rig.context->robot = nullptr;
  expectNamesNodeAnd(errorOf(rig, R"(<Grasp name="close"/>)"), "close", "no robot");
  EXPECT_THROW(rig.context->arm(), bt::RuntimeError);
}

TEST(TaskNodesBadInput, RegisteringWithoutContextThrows) {
  bt::BehaviorTreeFactory factory;
  EXPECT_THROW(nodes::registerTaskNodes(factory, nullptr), bt::RuntimeError);
}
