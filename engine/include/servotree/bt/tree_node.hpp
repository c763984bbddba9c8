// TreeNode: the base of every node. A tree ticks its root; each node's executeTick() applies
// the _skipIf/_failureIf/_successIf/_while preconditions, calls tick(), runs the
// _onSuccess/_onFailure/_post scripts and records the new status.
// Subclass one of the kinds in action_node.hpp, control_node.hpp or decorator_node.hpp.
// Thread-safety: a tree is ticked from one thread; emitWakeUpSignal() may be called from any.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "servotree/bt/blackboard.hpp"
#include "servotree/bt/expected.hpp"
#include "servotree/bt/ports.hpp"
#include "servotree/bt/script.hpp"
#include "servotree/bt/status.hpp"
#include "servotree/bt/tree_context.hpp"

namespace servotree::bt {

class TreeNode;

/// Scripts that decide whether a node runs at all (evaluated while it is IDLE, `_while` also
/// while RUNNING), in the order BehaviorTree.CPP checks them.
enum class PreCond : std::uint8_t { FAILURE_IF = 0, SUCCESS_IF, SKIP_IF, WHILE_TRUE, COUNT_ };
/// Scripts run after the node finishes (or is halted).
enum class PostCond : std::uint8_t { ON_HALTED = 0, ON_FAILURE, ON_SUCCESS, ALWAYS, COUNT_ };

/// The XML attribute of each condition: "_failureIf", "_onHalted", ...
std::string_view attributeName(PreCond condition);
std::string_view attributeName(PostCond condition);

/// Port name -> the text given in the XML ("{key}", a literal, or the declared default).
using PortsRemapping = std::map<std::string, std::string, std::less<>>;

/// What a node type is: its registration ID, kind, ports and a description (for `servotree nodes`).
struct TreeNodeManifest {
  NodeType type = NodeType::Undefined;
  std::string registration_id;
  PortsList ports;
  std::string description;
  /// How many children a control node accepts (from T::childrenRange(), if it has one);
  /// checked when a tree is loaded. max -1: no upper limit.
  int min_children = 1;
  int max_children = -1;
};

/// Everything the factory hands a node when it creates it.
struct NodeConfig {
  Blackboard::Ptr blackboard;
  std::shared_ptr<const EnumsTable> enums;
  PortsRemapping input_ports;
  PortsRemapping output_ports;
  const TreeNodeManifest* manifest = nullptr;
  std::uint16_t uid = 0;
  std::string path;     ///< unique within the tree: "job/grasp/pick" (names from the root down)
  std::string tree_id;  ///< the <BehaviorTree ID> the node's element is in
  std::string file;     ///< the XML file ("<string>" for text), for messages
  int line = 0;         ///< line of the node's element in that file
  std::map<PreCond, std::string> pre_conditions;    ///< script text by condition, as in the XML
  std::map<PostCond, std::string> post_conditions;
};

class TreeNode {
 public:
  using Ptr = std::unique_ptr<TreeNode>;

  TreeNode(std::string name, NodeConfig config);
  virtual ~TreeNode();
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  /// Ticks the node (preconditions, tick(), postconditions); returns SKIPPED without
  /// changing status() when a precondition skips it.
  virtual NodeStatus executeTick();

  /// Stops the node if it is running (halt()) and runs its _onHalted script.
  void haltNode();

  NodeStatus status() const { return status_; }
  /// Back to IDLE, telling observers if the status changed.
  void resetStatus() { setStatus(NodeStatus::IDLE); }

  const std::string& name() const { return name_; }
  const std::string& registrationName() const;
  const std::string& fullPath() const { return config_.path; }
  std::uint16_t uid() const { return config_.uid; }
  virtual NodeType type() const = 0;

  const NodeConfig& config() const { return config_; }
  NodeConfig& config() { return config_; }

  /// The value of an input port as T: the literal converted, or the blackboard entry it names.
  /// The error names the node, the port, the tree and the XML line.
  template <typename T>
  Expected<T> getInput(std::string_view port) const;
  template <typename T>
  Result getInput(std::string_view port, T& destination) const {
    auto value = getInput<T>(port);
    if (!value) return unexpected(value.error());
    destination = std::move(value).value();
    return {};
  }
  /// As getInput, but a missing or unreadable value throws RuntimeError.
  template <typename T>
  T getInputOrThrow(std::string_view port) const {
    return getInput<T>(port).value();
  }

  /// Writes an output port's blackboard entry.
  template <typename T>
  Result setOutput(std::string_view port, const T& value);

  /// Asks the tree to tick again soon (ends Tree::sleep early, lets tickOnce re-tick).
  void emitWakeUpSignal();
  /// True when the node belongs to a tree that can be woken up.
  bool requiresWakeUp() const { return context_ != nullptr; }

  /// "FILE:LINE: node 'name' (ID) in tree 'T'": the prefix of every message about this node.
  std::string describe() const;

  /// Called by the factory: the tree the node belongs to, and its parsed condition scripts.
  void attachToTree(TreeContext* context) { context_ = context; }
  void setConditionScripts(std::array<ScriptFunction, std::size_t(PreCond::COUNT_)> pre,
                           std::array<ScriptFunction, std::size_t(PostCond::COUNT_)> post);

 protected:
  /// The node's own behaviour. Called by executeTick().
  virtual NodeStatus tick() = 0;
  /// Stop what tick() started; must leave the node (and its children) IDLE.
  virtual void halt() = 0;
  /// Sets the status, telling observers (with a time stamp) only if any listen.
  void setStatus(NodeStatus new_status) {
    const NodeStatus previous = status_;
    status_ = new_status;
    if (previous != new_status && context_) {
      if (context_->status_mirror)
        context_->status_mirror[config_.uid].store(packStatusChange(previous, new_status), std::memory_order_relaxed);
      if (!context_->status_observers.empty()) notifyStatusChange(previous, new_status);
    }
  }

 private:
  void notifyStatusChange(NodeStatus previous, NodeStatus status);
  std::optional<NodeStatus> checkPreConditions();
  void runPostConditions(NodeStatus status);
  Any runScript(const ScriptFunction& script);
  bool evaluateCondition(const ScriptFunction& script, PreCond condition);
  std::string portError(std::string_view port, const std::string& problem) const;

  // The fields every tick touches come first, to share a cache line.
  NodeStatus status_ = NodeStatus::IDLE;
  bool has_conditions_ = false;
  TreeContext* context_ = nullptr;
  std::string name_;
  NodeConfig config_;
  std::array<ScriptFunction, std::size_t(PreCond::COUNT_)> pre_scripts_;
  std::array<ScriptFunction, std::size_t(PostCond::COUNT_)> post_scripts_;
};

template <typename T>
Expected<T> TreeNode::getInput(std::string_view port) const {
  auto it = config_.input_ports.find(port);
  if (it == config_.input_ports.end()) {
    const bool declared = config_.manifest && config_.manifest->ports.count(port) != 0;
    return unexpected(portError(port, declared ? "has no value and no default"
                                               : "is not an input port of this node type"));
  }
  const std::string& text = it->second;
  if (auto key = blackboardKeyOf(text, port)) {
    auto entry = config_.blackboard->getEntry(*key);
    if (!entry) return unexpected(portError(port, "blackboard entry '" + std::string(*key) + "' does not exist"));
    std::lock_guard<std::mutex> lock(entry->mutex);
    if (entry->value.empty())
      return unexpected(portError(port, "blackboard entry '" + std::string(*key) + "' has no value yet"));
    auto value = entry->value.template tryCast<T>();
    if (!value) return unexpected(portError(port, "blackboard entry '" + std::string(*key) + "': " + value.error()));
    return value;
  }
  if constexpr (std::is_enum_v<T>) {
    if (config_.enums) {
      if (auto e = config_.enums->find(text); e != config_.enums->end()) return static_cast<T>(e->second);
    }
  }
  try {
    return convertFromString<T>(text);
  } catch (const std::exception& e) {
    return unexpected(portError(port, e.what()));
  }
}

template <typename T>
Result TreeNode::setOutput(std::string_view port, const T& value) {
  auto it = config_.output_ports.find(port);
  if (it == config_.output_ports.end())
    return unexpected(portError(port, "is not an output port of this node type, or has no key"));
  auto key = blackboardKeyOf(it->second, port);
  if (!key) return unexpected(portError(port, "output ports need a blackboard key such as {name}, got '" + it->second + "'"));
  try {
    config_.blackboard->set(*key, value);
  } catch (const std::exception& e) {
    return unexpected(portError(port, e.what()));
  }
  return {};
}

}  // namespace servotree::bt
