// TreeNode::executeTick and friends: the precondition / tick / postcondition cycle of
// BehaviorTree.CPP v4 (see tree_node.hpp).
#include "servotree/bt/tree_node.hpp"

#include "servotree/bt/tree_context.hpp"

namespace servotree::bt {

std::string_view attributeName(PreCond condition) {
  switch (condition) {
    case PreCond::FAILURE_IF: return "_failureIf";
    case PreCond::SUCCESS_IF: return "_successIf";
    case PreCond::SKIP_IF: return "_skipIf";
    case PreCond::WHILE_TRUE: return "_while";
    case PreCond::COUNT_: break;
  }
  return "";
}

std::string_view attributeName(PostCond condition) {
  switch (condition) {
    case PostCond::ON_HALTED: return "_onHalted";
    case PostCond::ON_FAILURE: return "_onFailure";
    case PostCond::ON_SUCCESS: return "_onSuccess";
    case PostCond::ALWAYS: return "_post";
    case PostCond::COUNT_: break;
  }
  return "";
}

TreeNode::TreeNode(std::string name, NodeConfig config) : name_(std::move(name)), config_(std::move(config)) {}

TreeNode::~TreeNode() = default;

const std::string& TreeNode::registrationName() const {
  static const std::string none;
  return config_.manifest ? config_.manifest->registration_id : none;
}

std::string TreeNode::describe() const {
  std::string where = config_.file.empty() ? std::string() : config_.file + ":" + std::to_string(config_.line) + ": ";
  return where + "node '" + name_ + "' (" + registrationName() + ") in tree '" + config_.tree_id + "'";
}

std::string TreeNode::portError(std::string_view port, const std::string& problem) const {
  return describe() + ", port '" + std::string(port) + "': " + problem;
}

void TreeNode::setConditionScripts(std::array<ScriptFunction, std::size_t(PreCond::COUNT_)> pre,
                                   std::array<ScriptFunction, std::size_t(PostCond::COUNT_)> post) {
  pre_scripts_ = std::move(pre);
  post_scripts_ = std::move(post);
  has_conditions_ = false;
  for (const auto& s : pre_scripts_) has_conditions_ |= bool(s);
  for (const auto& s : post_scripts_) has_conditions_ |= bool(s);
}

void TreeNode::notifyStatusChange(NodeStatus previous, NodeStatus status) {
  const auto now = Clock::now();
  for (auto& [id, callback] : context_->status_observers) callback(now, *this, previous, status);
}

void TreeNode::emitWakeUpSignal() {
  if (context_) context_->wake_up.emit();
}

Any TreeNode::runScript(const ScriptFunction& script) {
  ScriptEnvironment environment{config_.blackboard, config_.enums};
  try {
    return script(environment);
  } catch (const std::exception& e) {
    throw RuntimeError(describe() + ": " + e.what());
  }
}

bool TreeNode::evaluateCondition(const ScriptFunction& script, PreCond condition) {
  const Any value = runScript(script);
  auto truth = value.tryCast<bool>();
  if (!truth) throw RuntimeError(describe() + ": " + std::string(attributeName(condition)) + ": " + truth.error());
  return truth.value();
}

std::optional<NodeStatus> TreeNode::checkPreConditions() {
  for (std::size_t index = 0; index < pre_scripts_.size(); ++index) {
    const ScriptFunction& script = pre_scripts_[index];
    if (!script) continue;
    const auto condition = static_cast<PreCond>(index);
    if (status_ == NodeStatus::IDLE || status_ == NodeStatus::SKIPPED) {
      const bool value = evaluateCondition(script, condition);
      if (value) {
        if (condition == PreCond::FAILURE_IF) return NodeStatus::FAILURE;
        if (condition == PreCond::SUCCESS_IF) return NodeStatus::SUCCESS;
        if (condition == PreCond::SKIP_IF) return NodeStatus::SKIPPED;
      } else if (condition == PreCond::WHILE_TRUE) {
        return NodeStatus::SKIPPED;
      }
    } else if (status_ == NodeStatus::RUNNING && condition == PreCond::WHILE_TRUE) {
      if (!evaluateCondition(script, condition)) {
        haltNode();
        return NodeStatus::SKIPPED;
      }
    }
  }
  return std::nullopt;
}

void TreeNode::runPostConditions(NodeStatus status) {
  const auto& on_success = post_scripts_[std::size_t(PostCond::ON_SUCCESS)];
  const auto& on_failure = post_scripts_[std::size_t(PostCond::ON_FAILURE)];
  const auto& always = post_scripts_[std::size_t(PostCond::ALWAYS)];
  if (status == NodeStatus::SUCCESS && on_success) runScript(on_success);
  else if (status == NodeStatus::FAILURE && on_failure) runScript(on_failure);
  if (always) runScript(always);
}

NodeStatus TreeNode::executeTick() {
  NodeStatus new_status;
  std::optional<NodeStatus> forced;
  if (has_conditions_) forced = checkPreConditions();
  if (forced) {
    new_status = *forced;
  } else if (context_ && !context_->tick_observers.empty()) {
    const auto start = Clock::now();
    new_status = tick();
    const auto duration = Clock::now() - start;
    for (auto& [id, callback] : context_->tick_observers) callback(*this, new_status, duration);
  } else {
    new_status = tick();
  }
  if (has_conditions_ && isStatusCompleted(new_status)) runPostConditions(new_status);
  // A skipped node stays (or goes back to) IDLE; only its parent learns it was skipped. A
  // control node whose children were all skipped had set itself RUNNING inside tick().
  if (new_status != NodeStatus::SKIPPED) setStatus(new_status);
  else if (status_ != NodeStatus::IDLE) setStatus(NodeStatus::IDLE);
  return new_status;
}

void TreeNode::haltNode() {
  halt();
  if (const auto& on_halted = post_scripts_[std::size_t(PostCond::ON_HALTED)]) runScript(on_halted);
}

void WakeUpSignal::emit() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ready_ = true;
  }
  condition_.notify_all();
}

bool WakeUpSignal::waitFor(std::chrono::nanoseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (timeout.count() > 0) condition_.wait_for(lock, timeout, [this] { return ready_; });
  const bool woken = ready_;
  ready_ = false;
  return woken;
}

}  // namespace servotree::bt
