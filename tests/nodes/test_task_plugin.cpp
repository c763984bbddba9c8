// How node types reach the task context: registerTaskNodes for servotree's own, a task plugin
// (SERVOTREE_REGISTER_TASK_NODES) for a user's; and the model `servotree nodes --xml` gives Groot2.
#include <gtest/gtest.h>

#include "nodes_test_util.hpp"
#include "servotree/nodes/task_plugin.hpp"

using namespace servotree;
using nodes::test::Rig;
using nodes::test::treeXml;

TEST(TaskNodeRegistry, EveryTaskNodePortHasADescriptionAndEveryNodeOne) {
  Rig rig(servo::DemoSet(), 0, false);
  const std::vector<std::string> ids{"SelectDemo", "ServoToFrame", "Grasp", "Insert", "IsHolding", "AnyDemoMatches", "GoHome"};
  for (const std::string& id : ids) {
    const auto it = rig.factory->manifests().find(id);
    ASSERT_NE(it, rig.factory->manifests().end()) << id;
    EXPECT_FALSE(it->second.description.empty()) << id;
    EXPECT_TRUE(it->second.ports.count("reason")) << id;
    for (const auto& [port, info] : it->second.ports) EXPECT_FALSE(info.description().empty()) << id << "." << port;
  }
  const std::string model = rig.factory->writeTreeNodesModelXML();
  for (const std::string& id : ids) EXPECT_NE(model.find("ID=\"" + id + "\""), std::string::npos) << id;
}

#ifdef SERVOTREE_TASK_NODES_PLUGIN
TEST(TaskPlugin, PluginNodeReadsTheRobotThroughTheContext) {
  Rig rig(servo::DemoSet(), 0, false);
  nodes::loadTaskPlugin(*rig.factory, SERVOTREE_TASK_NODES_PLUGIN, rig.context);
  bt::Tree tree = rig.factory->createTreeFromFile(std::string(SERVOTREE_SOURCE_DIR) + "/examples/custom_node/gripper.xml");
  EXPECT_EQ(tree.tickOnce(), bt::NodeStatus::SUCCESS);  // the fingers start open
  EXPECT_NEAR(tree.rootBlackboard()->get<double>("width_mm"), rig.world->gripperWidth() * 1000.0, 1e-9);
  // The same context: a node of the plugin and one of servotree see the same robot.
  bt::Tree closed = rig.factory->createTreeFromText(
      treeXml(R"(<Sequence><Grasp/><GripperWiderThan min_mm="60"/></Sequence>)"));
  EXPECT_EQ(closed.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::FAILURE);
}
#endif

#ifdef SERVOTREE_CUSTOM_NODES_PLUGIN
TEST(TaskPlugin, PlainEnginePluginLoadsThroughTheTaskLoader) {
  Rig rig(servo::DemoSet(), 0, false);
  nodes::loadTaskPlugin(*rig.factory, SERVOTREE_CUSTOM_NODES_PLUGIN, rig.context);
  EXPECT_TRUE(rig.factory->manifests().count("CountTo"));
}
#endif

TEST(TaskPlugin, MissingLibraryIsAnErrorNamingIt) {
  Rig rig(servo::DemoSet(), 0, false);
  try {
    nodes::loadTaskPlugin(*rig.factory, "no/such/libplugin.so", rig.context);
    FAIL() << "no error";
  } catch (const bt::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/libplugin.so"), std::string::npos) << e.what();
  }
}
