// The base every task node builds on: a bt node kind (SyncActionNode, StatefulActionNode,
// ConditionNode) plus the shared TaskContext it was registered with, and the two ways a task
// node ends badly: FAILURE with a reason (written to its `reason` port and reported as a
// "failure" StepEvent), or a bt::RuntimeError for invalid configuration, whose message starts
// with describe() so the command line names the file, line and node. A plugin's nodes may derive
// from it too (docs/nodes.md).
#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "servotree/bt/action_node.hpp"
#include "servotree/bt/errors.hpp"
#include "servotree/nodes/task_context.hpp"

namespace servotree::nodes {

/// One JSON object built field by field, for StepEvent::json. Non-finite numbers become null
/// (JSON has no infinity); strings are escaped.
class JsonObject {
 public:
  JsonObject& add(std::string_view key, std::string_view value);
  JsonObject& add(std::string_view key, const char* value) { return add(key, std::string_view(value)); }
  JsonObject& add(std::string_view key, double value);
  JsonObject& add(std::string_view key, int value) { return add(key, static_cast<long long>(value)); }
  JsonObject& add(std::string_view key, long long value);
  JsonObject& add(std::string_view key, bool value);
  /// `json` is already valid JSON (an array or object).
  JsonObject& addRaw(std::string_view key, std::string_view json);
  /// Appends the fields of `other`.
  JsonObject& append(const JsonObject& other);
  std::string str() const { return "{" + body_ + "}"; }

 private:
  void key(std::string_view key);
  std::string body_;
};

/// A number as JSON: the shortest round-trip text, or null when not finite.
std::string jsonNumber(double value);
/// "21.4": a score or a width for a one-line message (one decimal, "inf" when infinite).
std::string formatShort(double value);

/// The items of a `;`-separated list port, trimmed, empty items dropped ("a; b;" -> {a, b}).
std::vector<std::string> splitList(std::string_view text);
/// "a, b, c".
std::string joinList(const std::vector<std::string>& items);

/// The `reason` output every task node has: why it last returned FAILURE.
inline std::pair<std::string, bt::PortInfo> reasonPort() {
  return bt::OutputPort<std::string>("reason", "{reason}",
                                     "why the node returned FAILURE (also reported as a 'failure' step)");
}

/// The parts of demo `index` of the context's pool ("grasp", "insert", ...), in frame order.
std::vector<std::string> demoParts(const TaskContext& context, std::size_t index);

/// `Base` is the bt node kind; the constructor is (name, config, context), which is how
/// registerTaskNodes and a plugin's SERVOTREE_REGISTER_TASK_NODES register it:
/// factory.registerNodeType<MyNode>("MyNode", context).
template <typename Base>
class TaskNode : public Base {
 public:
  TaskNode(const std::string& name, bt::NodeConfig config, TaskContextPtr context)
      : Base(name, std::move(config)), context_(std::move(context)) {
    if (!context_) throw bt::RuntimeError(this->describe() + ": registered without a task context");
  }

 protected:
  TaskContext& context() const { return *context_; }

  /// The context's robot; without one, a RuntimeError naming this node.
  robot::Robot& arm() const {
    if (!context_->robot) invalid("the task context has no robot");
    return *context_->robot;
  }
  /// The context's optical flow; without one, a RuntimeError naming this node.
  servo::OpticalFlow& flow() const {
    if (!context_->flow) invalid("the task context has no optical flow");
    return *context_->flow;
  }

  /// Invalid configuration: throws bt::RuntimeError "<describe()>: <what>".
  [[noreturn]] void invalid(const std::string& what) const { throw bt::RuntimeError(this->describe() + ": " + what); }

  /// An input port's value; a missing or unreadable one is invalid configuration (the engine's
  /// message already names the node, port, tree and line).
  template <typename T>
  T input(std::string_view port) const {
    auto value = this->template getInput<T>(port);
    if (!value) throw bt::RuntimeError(value.error());
    return std::move(value).value();
  }

  /// Writes an output port; an output the tree left unconnected is not an error.
  template <typename T>
  void output(std::string_view port, const T& value) {
    (void)this->setOutput(port, value);
  }

  /// One StepEvent from this node; its json holds node, path, type, kind and message, then `fields`.
  void emitStep(const std::string& kind, const std::string& message, JsonObject fields = {}) const {
    if (!context_->report) return;
    JsonObject json;
    json.add("node", this->name()).add("path", this->fullPath()).add("type", this->registrationName()).add("kind", kind);
    json.add("message", message).append(fields);
    context_->emit(StepEvent{this->name(), kind, message, json.str()});
  }

  /// FAILURE with `reason`: written to the `reason` port and, when `report` is set, reported as
  /// a "failure" step.
  bt::NodeStatus fail(const std::string& reason, bool report = true) {
    output("reason", reason);
    if (report) emitStep("failure", reason, JsonObject().add("reason", reason));
    return bt::NodeStatus::FAILURE;
  }

  /// Index of demo `name` in the pool; an unknown name is invalid configuration.
  std::size_t demoIndex(const std::string& name) const {
    if (context_->pool.empty()) invalid("the task context's demonstration pool is empty");
    if (auto i = context_->pool.find(name)) return *i;
    std::vector<std::string> names;
    for (const servo::DemoSetEntry& e : context_->pool.entries()) names.push_back(e.demo.name);
    if (names.size() > 20) {
      const std::size_t more = names.size() - 20;
      names.resize(20);
      names.push_back("... " + std::to_string(more) + " more");
    }
    invalid("unknown demo '" + name + "' (the pool holds " + joinList(names) + ")");
  }

  /// Checks that demo `index` has `part`; otherwise invalid configuration naming its parts.
  void requirePart(std::size_t index, const std::string& part) const {
    if (context_->pool.partStart(index, part)) return;
    invalid("demo '" + context_->pool[index].demo.name + "' has no part '" + part + "' (its parts: " +
            joinList(demoParts(*context_, index)) + ")");
  }

 private:
  TaskContextPtr context_;
};

}  // namespace servotree::nodes
