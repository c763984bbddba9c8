// Task-node plugins: a shared library whose nodes share the host's TaskContext (the robot, the
// demo pool, the flow, ...), typed, without global state. In the plugin:
//   #include <servotree/nodes/task_plugin.hpp>
//   SERVOTREE_REGISTER_TASK_NODES(factory, context) {
//     factory.registerNodeType<MyNode>("MyNode", context);   // MyNode(name, config, TaskContextPtr)
//   }
// The host loads it with loadTaskPlugin(). Plain engine plugins (SERVOTREE_REGISTER_NODES) load
// the same way. Example: examples/custom_node/task_nodes.cpp; docs/nodes.md.
#pragma once

#include <filesystem>

#include "servotree/bt/factory.hpp"
#include "servotree/nodes/task_context.hpp"

namespace servotree::nodes {

/// Loads `library` and lets it register its node types: with the task entry point
/// servotree_register_task_nodes (SERVOTREE_REGISTER_TASK_NODES) its nodes get `context`;
/// a library with only the engine's entry point (SERVOTREE_REGISTER_NODES) is loaded as a
/// plain plugin (BehaviorTreeFactory::registerFromPlugin). Throws bt::RuntimeError naming the
/// library: not found, not loadable, no entry point, or what its registration threw.
void loadTaskPlugin(bt::BehaviorTreeFactory& factory, const std::filesystem::path& library,
                    const TaskContextPtr& context);

}  // namespace servotree::nodes

/// In a task-node plugin: SERVOTREE_REGISTER_TASK_NODES(factory, context) { ... }.
#define SERVOTREE_REGISTER_TASK_NODES(factory_name, context_name)                                   \
  extern "C" __attribute__((visibility("default"))) void servotree_register_task_nodes(             \
      servotree::bt::BehaviorTreeFactory& factory_name, const servotree::nodes::TaskContextPtr& context_name)
