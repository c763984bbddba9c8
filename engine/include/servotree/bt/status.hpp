// Node statuses and node kinds, as in BehaviorTree.CPP v4.
// See tree_node.hpp for how a node moves between them.
#pragma once

#include <cstdint>
#include <ostream>
#include <string_view>

namespace servotree::bt {

/// What a tick returned. IDLE: not ticked since the last reset; SKIPPED: a precondition
/// (`_skipIf`, `_while`) kept the node from running, and the node itself stays IDLE.
enum class NodeStatus : std::uint8_t { IDLE = 0, RUNNING = 1, SUCCESS = 2, FAILURE = 3, SKIPPED = 4 };

/// The family a node type belongs to (what the XML model and Groot2 call it).
enum class NodeType : std::uint8_t { Undefined = 0, Action, Condition, Control, Decorator, SubTree };

/// SUCCESS or FAILURE: the node has finished.
constexpr bool isStatusCompleted(NodeStatus s) {
  return s == NodeStatus::SUCCESS || s == NodeStatus::FAILURE;
}
/// RUNNING, SUCCESS or FAILURE: the node has been ticked and not reset.
constexpr bool isStatusActive(NodeStatus s) {
  return s != NodeStatus::IDLE && s != NodeStatus::SKIPPED;
}

std::string_view toString(NodeStatus status);
std::string_view toString(NodeType type);
std::ostream& operator<<(std::ostream& out, NodeStatus status);
std::ostream& operator<<(std::ostream& out, NodeType type);

}  // namespace servotree::bt
