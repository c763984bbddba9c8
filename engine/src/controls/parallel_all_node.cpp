// ParallelAll, as BehaviorTree.CPP v4's ParallelAllNode.
#include "servotree/bt/controls/parallel_all_node.hpp"

#include <algorithm>

#include "node_helpers.hpp"
#include "port_cache.hpp"

namespace servotree::bt {

NodeStatus ParallelAllNode::tick() {
  const int max_failures = readCachedInput<int>(*this, "max_failures", max_failures_literal_).value();
  const std::size_t children_count = children_.size();
  failure_threshold_ = max_failures >= 0 ? std::size_t(max_failures)
                                         : std::size_t(std::max(int(children_count) + max_failures + 1, 0));
  if (children_count < failure_threshold_)
    throw LogicError(describe() + ": max_failures is " + std::to_string(max_failures) + " but there are only " +
                     std::to_string(children_count) + " children; it can never fail");
  if (completed_.size() != children_count) {
    completed_.assign(children_count, false);
    completed_count_ = 0;
  }

  setStatus(NodeStatus::RUNNING);
  std::size_t skipped_count = 0;

  for (std::size_t i = 0; i < children_count; ++i) {
    if (completed_[i]) continue;
    TreeNode* child = children_[i];
    switch (child->executeTick()) {
      case NodeStatus::SUCCESS:
        completed_[i] = true;
        ++completed_count_;
        break;
      case NodeStatus::FAILURE:
        completed_[i] = true;
        ++completed_count_;
        ++failure_count_;
        break;
      case NodeStatus::RUNNING:
        break;
      case NodeStatus::SKIPPED:
        ++skipped_count;
        break;
      case NodeStatus::IDLE:
        throwChildReturnedIdle(*this, *child);
    }
  }

  if (skipped_count == children_count) return NodeStatus::SKIPPED;
  if (skipped_count + completed_count_ >= children_count) {
    resetChildren();
    const NodeStatus result = failure_count_ >= failure_threshold_ ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
    clear();
    return result;
  }
  return NodeStatus::RUNNING;
}

void ParallelAllNode::clear() {
  std::fill(completed_.begin(), completed_.end(), false);
  completed_count_ = 0;
  failure_count_ = 0;
}

void ParallelAllNode::halt() {
  clear();
  ControlNode::halt();
}

}  // namespace servotree::bt
