// Tree: ticking (tickOnce's wake-up loop, tickWhileRunning's sleep), halting, observers.
#include "servotree/bt/tree.hpp"

#include <algorithm>

namespace servotree::bt {

ObserverHandle& ObserverHandle::operator=(ObserverHandle&& other) noexcept {
  if (this != &other) {
    reset();
    context_ = std::move(other.context_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

void ObserverHandle::reset() {
  if (auto context = context_.lock(); context && id_ != 0) {
    auto drop = [this](auto& list) {
      list.erase(std::remove_if(list.begin(), list.end(), [this](const auto& entry) { return entry.first == id_; }),
                 list.end());
    };
    drop(context->status_observers);
    drop(context->tick_observers);
  }
  context_.reset();
  id_ = 0;
}

Tree::Tree() : context_(std::make_shared<TreeContext>()) {}
Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&&) noexcept = default;

Tree::~Tree() {
  // Halt what still runs, so stateful actions stop the motion they commanded.
  if (TreeNode* root = rootNode(); root && root->status() == NodeStatus::RUNNING) {
    try {
      haltTree();
    } catch (...) {
    }
  }
}

std::size_t Tree::addSubtree(Subtree subtree) {
  subtrees_.push_back(std::move(subtree));
  return subtrees_.size() - 1;
}

TreeNode* Tree::rootNode() const {
  if (subtrees_.empty() || subtrees_.front().nodes.empty()) return nullptr;
  return subtrees_.front().nodes.front().get();
}

Blackboard::Ptr Tree::rootBlackboard() const {
  return subtrees_.empty() ? nullptr : subtrees_.front().blackboard;
}

NodeStatus Tree::tickRoot(bool repeat_on_wake_up) {
  TreeNode* root = rootNode();
  if (!root) throw RuntimeError("the tree is empty");
  NodeStatus status = root->executeTick();
  while (repeat_on_wake_up && status == NodeStatus::RUNNING && context_->wake_up.waitFor(std::chrono::nanoseconds(0)))
    status = root->executeTick();
  if (isStatusCompleted(status)) root->resetStatus();
  return status;
}

NodeStatus Tree::tickExactlyOnce() { return tickRoot(false); }

NodeStatus Tree::tickOnce() { return tickRoot(true); }

NodeStatus Tree::tickWhileRunning(std::chrono::milliseconds period, long max_ticks) {
  NodeStatus status = NodeStatus::IDLE;
  long ticks = 0;
  while (status == NodeStatus::IDLE || status == NodeStatus::RUNNING) {
    if (max_ticks > 0 && ticks >= max_ticks) break;
    status = tickOnce();
    ++ticks;
    if (status == NodeStatus::RUNNING && period.count() > 0) sleep(period);
  }
  return status;
}

bool Tree::sleep(std::chrono::nanoseconds timeout) { return context_->wake_up.waitFor(timeout); }

void Tree::haltTree() {
  TreeNode* root = rootNode();
  if (!root) return;
  if (root->status() == NodeStatus::RUNNING) root->haltNode();
  applyVisitor([](const TreeNode& node) { const_cast<TreeNode&>(node).resetStatus(); });
}

void Tree::applyVisitor(const std::function<void(const TreeNode&)>& visitor) const {
  for (const auto& subtree : subtrees_)
    for (const auto& node : subtree.nodes) visitor(*node);
}

std::size_t Tree::nodeCount() const {
  std::size_t count = 0;
  for (const auto& subtree : subtrees_) count += subtree.nodes.size();
  return count;
}

ObserverHandle Tree::subscribeToStatusChanges(StatusChangeCallback callback) {
  const std::uint64_t id = context_->next_observer_id++;
  context_->status_observers.emplace_back(id, std::move(callback));
  return ObserverHandle(context_, id);
}

ObserverHandle Tree::subscribeToTicks(TickCallback callback) {
  const std::uint64_t id = context_->next_observer_id++;
  context_->tick_observers.emplace_back(id, std::move(callback));
  return ObserverHandle(context_, id);
}

}  // namespace servotree::bt
