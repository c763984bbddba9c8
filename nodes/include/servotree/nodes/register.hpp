// Registers servotree's task nodes (SelectDemo, ServoToFrame, Grasp, Insert, IsHolding,
// AnyDemoMatches, GoHome, ...) in a factory, every one bound to the same TaskContext.
// The nodes and their ports: docs/nodes.md.
#pragma once

#include "servotree/bt/factory.hpp"
#include "servotree/nodes/task_context.hpp"

namespace servotree::nodes {

/// Registers every task node type with `context` as its extra constructor argument. The
/// context must stay alive while trees built by the factory exist (each node keeps a share of
/// it). Throws bt::RuntimeError for a null context, bt::LogicError if a type is already registered.
void registerTaskNodes(bt::BehaviorTreeFactory& factory, TaskContextPtr context);

}  // namespace servotree::nodes
