// Parallel, as BehaviorTree.CPP v4's ParallelNode (thresholds checked after every child).
#include "servotree/bt/controls/parallel_node.hpp"

#include <algorithm>

#include "node_helpers.hpp"
#include "port_cache.hpp"

namespace servotree::bt {
namespace {
std::size_t resolveThreshold(int threshold, std::size_t children_count) {
  if (threshold >= 0) return std::size_t(threshold);
  return std::size_t(std::max(int(children_count) + threshold + 1, 0));
}
}  // namespace

std::size_t ParallelNode::successThreshold() const { return resolveThreshold(success_threshold_, children_.size()); }
std::size_t ParallelNode::failureThreshold() const { return resolveThreshold(failure_threshold_, children_.size()); }

NodeStatus ParallelNode::tick() {
  success_threshold_ = readCachedInput<int>(*this, "success_count", success_literal_).value();
  failure_threshold_ = readCachedInput<int>(*this, "failure_count", failure_literal_).value();

  const std::size_t children_count = children_.size();
  const std::size_t required_successes = successThreshold();
  if (children_count < required_successes)
    throw LogicError(describe() + ": success_count is " + std::to_string(success_threshold_) + " but there are only " +
                     std::to_string(children_count) + " children; it can never succeed");
  if (children_count < failureThreshold())
    throw LogicError(describe() + ": failure_count is " + std::to_string(failure_threshold_) + " but there are only " +
                     std::to_string(children_count) + " children; it can never fail");
  if (completed_.size() != children_count) completed_.assign(children_count, false);

  setStatus(NodeStatus::RUNNING);
  std::size_t skipped_count = 0;

  for (std::size_t i = 0; i < children_count; ++i) {
    if (!completed_[i]) {
      TreeNode* child = children_[i];
      switch (child->executeTick()) {
        case NodeStatus::SKIPPED:
          ++skipped_count;
          break;
        case NodeStatus::SUCCESS:
          completed_[i] = true;
          ++success_count_;
          break;
        case NodeStatus::FAILURE:
          completed_[i] = true;
          ++failure_count_;
          break;
        case NodeStatus::RUNNING:
          break;
        case NodeStatus::IDLE:
          throwChildReturnedIdle(*this, *child);
      }
    }

    // Checked after each child, as BehaviorTree.CPP does: the later children are not
    // ticked once the outcome is known. With a negative success_count, skipped children
    // count as successes.
    if (success_count_ >= required_successes ||
        (success_threshold_ < 0 && success_count_ + skipped_count >= required_successes)) {
      clear();
      resetChildren();
      return NodeStatus::SUCCESS;
    }
    // FAILURE once success is out of reach, or failure_count children failed.
    if (children_count - failure_count_ < required_successes || failure_count_ == failureThreshold()) {
      clear();
      resetChildren();
      return NodeStatus::FAILURE;
    }
  }
  return skipped_count == children_count ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
}

void ParallelNode::clear() {
  std::fill(completed_.begin(), completed_.end(), false);
  success_count_ = 0;
  failure_count_ = 0;
}

void ParallelNode::halt() {
  clear();
  ControlNode::halt();
}

}  // namespace servotree::bt
