// Small helpers shared by the built-in nodes: the error for a child that returned IDLE, and
// parsing / running a node's own script so that errors name the node.
#pragma once

#include <string_view>

#include "servotree/bt/errors.hpp"
#include "servotree/bt/script.hpp"
#include "servotree/bt/tree_node.hpp"

namespace servotree::bt {

/// A child must never return IDLE from executeTick(); this is a bug in that child.
[[noreturn]] inline void throwChildReturnedIdle(const TreeNode& parent, const TreeNode& child) {
  throw LogicError(parent.describe() + ": child '" + child.name() + "' (" + child.registrationName() +
                   ") returned IDLE; a child must return RUNNING, SUCCESS, FAILURE or SKIPPED");
}

/// The blackboard key named by port `entry` ("{key}" or a bare "key"), read when the node is
/// built (SkipUnlessUpdated, WasEntryUpdated). Throws LogicError if the port is missing or empty.
inline std::string entryKeyOf(const TreeNode& node) {
  const auto& ports = node.config().input_ports;
  auto it = ports.find("entry");
  if (it == ports.end() || it->second.empty())
    throw LogicError(node.describe() + ": port 'entry' is missing; give the blackboard entry to watch, e.g. entry=\"{goal}\"");
  if (auto key = blackboardKeyOf(it->second, "entry")) return std::string(*key);
  return it->second;
}

/// parseScript(code), with a ScriptError rethrown as RuntimeError prefixed by the node and port.
inline ScriptFunction parseNodeScript(const TreeNode& node, std::string_view port, std::string_view code) {
  try {
    return parseScript(code);
  } catch (const std::exception& e) {
    throw RuntimeError(node.describe() + ", port '" + std::string(port) + "': " + e.what());
  }
}

/// Evaluates `script` on the node's blackboard and enums; errors are prefixed by the node.
inline Any runNodeScript(const TreeNode& node, const ScriptFunction& script) {
  ScriptEnvironment environment{node.config().blackboard, node.config().enums};
  try {
    return script(environment);
  } catch (const std::exception& e) {
    throw RuntimeError(node.describe() + ": " + e.what());
  }
}

/// The script of port `port`, parsed again only when its text changed (a {key} may hold a
/// script that changes between ticks). A literal is parsed once and never read again.
class PortScript {
 public:
  explicit PortScript(const char* port) : port_(port) {}

  /// The parsed script, reading the port and parsing its text if it changed. Throws RuntimeError.
  const ScriptFunction& load(const TreeNode& node) {
    if (literal_) return function_;
    std::string text = node.getInputOrThrow<std::string>(port_);
    if (!function_ || text != text_) {
      function_ = parseNodeScript(node, port_, text);
      text_ = std::move(text);
    }
    return function_;
  }
  /// Parses a literal script now (at construction, so that a bad script fails the tree's
  /// creation); a {key} is left for load() at the first tick.
  void loadIfLiteral(const TreeNode& node) {
    const auto& ports = node.config().input_ports;
    auto it = ports.find(port_);
    if (it != ports.end() && blackboardKeyOf(it->second, port_)) return;
    load(node);
    literal_ = true;
  }

 private:
  const char* port_;
  std::string text_;
  ScriptFunction function_;
  bool literal_ = false;
};

}  // namespace servotree::bt
