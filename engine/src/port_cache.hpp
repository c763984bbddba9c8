// readCachedInput: an input port read as BehaviorTree.CPP reads it on every tick, without
// converting a literal again each time (a literal cannot change; a {key} can, and is re-read).
#pragma once

#include <optional>
#include <string_view>

#include "servotree/bt/tree_node.hpp"

namespace servotree::bt {

/// The value of `port` as T, or the error (naming node, port and tree) getInput gives.
template <typename T>
Expected<T> readCachedInput(const TreeNode& node, std::string_view port, std::optional<T>& cache) {
  if (cache) return *cache;
  Expected<T> value = node.getInput<T>(port);
  if (!value) return value;
  const auto& ports = node.config().input_ports;
  if (auto it = ports.find(port); it != ports.end() && !blackboardKeyOf(it->second, port)) cache = *value;
  return value;
}

}  // namespace servotree::bt
