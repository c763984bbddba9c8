// LoopInt / LoopDouble / LoopString / LoopBool, with BehaviorTree.CPP v4's semantics: one
// value per run of the child, RUNNING in between, FAILURE when the child fails, `if_empty`
// for an empty queue; a literal list starts afresh each run, a blackboard queue is consumed.
#include <gtest/gtest.h>

#include "servotree/bt/decorators/loop_node.hpp"
#include "test_helpers.hpp"

namespace servotree::bt {
namespace {

using testing::Contains;
using testing::NodeTest;

class LoopNodes : public NodeTest {};

TEST_F(LoopNodes, LoopIntGivesEachValueOfALiteralListToItsChild) {
  auto bb = Blackboard::create();
  bb->set("sum", 0);
  Tree tree = load("<LoopInt queue=\"1;2;3\" value=\"{v}\"><Script code=\"sum += v\"/></LoopInt>", bb);
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("sum"), 6);
  EXPECT_EQ(bb->get<int>("v"), 3);
}

TEST_F(LoopNodes, ReturnsRunningBetweenValuesAndIfEmptyAtTheEnd) {
  auto bb = Blackboard::create();
  Tree tree = load("<LoopString queue=\"a; b\" value=\"{s}\"><AlwaysSuccess/></LoopString>", bb);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<std::string>("s"), "a");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<std::string>("s"), "b");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST_F(LoopNodes, ALiteralListStartsAgainEachTimeTheLoopStarts) {
  auto bb = Blackboard::create();
  bb->set("count", 0);
  Tree tree = load("<LoopDouble queue=\"0.5;1.5\" value=\"{x}\"><Script code=\"count += 1\"/></LoopDouble>", bb);
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("count"), 4);
  EXPECT_DOUBLE_EQ(bb->get<double>("x"), 1.5);
}

TEST_F(LoopNodes, ChildFailureEndsTheLoopWithFailure) {
  auto bb = Blackboard::create();
  Tree tree = load("<LoopBool queue=\"true;false;true\" value=\"{b}\"><ScriptCondition code=\"b\"/></LoopBool>", bb);
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::FAILURE);
  EXPECT_FALSE(bb->get<bool>("b"));
}

TEST_F(LoopNodes, EmptyQueueGivesIfEmpty) {
  Tree skipped = load("<LoopInt queue=\"\" if_empty=\"SKIPPED\" value=\"{v}\"><AlwaysFailure/></LoopInt>");
  EXPECT_EQ(skipped.tickExactlyOnce(), NodeStatus::SKIPPED);
  Tree failed = load("<LoopInt queue=\"\" if_empty=\"FAILURE\" value=\"{v}\"><AlwaysSuccess/></LoopInt>");
  EXPECT_EQ(failed.tickExactlyOnce(), NodeStatus::FAILURE);
}

TEST_F(LoopNodes, ABlackboardQueueIsConsumedInPlace) {
  auto bb = Blackboard::create();
  auto queue = std::make_shared<std::deque<int>>(std::deque<int>{4, 5, 6});
  bb->set("q", queue);
  Tree tree = load("<LoopInt queue=\"{q}\" value=\"{v}\"><AlwaysSuccess/></LoopInt>", bb);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(queue->size(), 2u);
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_TRUE(queue->empty());
  // Consumed: running again finds it empty.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("v"), 6);
}

TEST_F(LoopNodes, AQueueWrittenAsTextIsReadOncePerRun) {
  auto bb = Blackboard::create();
  bb->set("count", 0);
  Tree tree = load("<Sequence><Script code=\"q := '7;8'\"/>"
                   "<LoopInt queue=\"{q}\" value=\"{v}\"><Script code=\"count += 1\"/></LoopInt></Sequence>",
                   bb);
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("count"), 2);
  EXPECT_EQ(bb->get<int>("v"), 8);
}

TEST_F(LoopNodes, ARunningChildIsTickedAgainBeforeTheNextValue) {
  Tree tree = load("<LoopInt queue=\"1;2\" value=\"{v}\"><Counting name=\"c\" running_ticks=\"1\"/></LoopInt>");
  auto& counting = node<testing::CountingAction>(tree, "c");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counting.starts, 1);
  EXPECT_EQ(counting.runs, 1);
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(counting.starts, 2);
}

TEST_F(LoopNodes, HaltingTheLoopHaltsTheChildAndRestartsTheList) {
  auto bb = Blackboard::create();
  Tree tree = load("<LoopInt queue=\"1;2\" value=\"{v}\"><Counting name=\"c\" running_ticks=\"-1\"/></LoopInt>", bb);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(node<testing::CountingAction>(tree, "c").halts, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(bb->get<int>("v"), 1);
}

TEST_F(LoopNodes, ABadLiteralListIsALoadError) {
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(load("<LoopInt queue=\"1;two\" value=\"{v}\"><AlwaysSuccess/></LoopInt>")),
                       "port 'queue'"));
}

TEST_F(LoopNodes, AllFourAreRegisteredWithBehaviorTreeCppsPorts) {
  for (const char* id : {"LoopInt", "LoopDouble", "LoopString", "LoopBool"}) {
    const auto& manifest = factory.manifests().at(id);
    EXPECT_EQ(manifest.type, NodeType::Decorator) << id;
    EXPECT_EQ(manifest.ports.at("queue").direction(), PortDirection::INOUT) << id;
    EXPECT_EQ(manifest.ports.at("if_empty").defaultValue().value_or(""), "SUCCESS") << id;
    EXPECT_EQ(manifest.ports.at("value").direction(), PortDirection::OUTPUT) << id;
  }
}

}  // namespace
}  // namespace servotree::bt
