// RetryUntilSuccessful, as BehaviorTree.CPP v4's RetryNode.
#include "servotree/bt/decorators/retry_node.hpp"

#include "node_helpers.hpp"
#include "port_cache.hpp"

namespace servotree::bt {

NodeStatus RetryNode::tick() {
  max_attempts_ = readCachedInput<int>(*this, "num_attempts", num_attempts_literal_).value();
  bool do_loop = try_count_ < max_attempts_ || max_attempts_ == -1;
  setStatus(NodeStatus::RUNNING);

  while (do_loop) {
    const NodeStatus previous = child_->status();
    const NodeStatus child_status = child_->executeTick();
    switch (child_status) {
      case NodeStatus::SUCCESS:
        try_count_ = 0;
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE: {
        ++try_count_;
        // The child may have changed num_attempts (a {key}); an unreadable value keeps the old.
        if (auto attempts = readCachedInput<int>(*this, "num_attempts", num_attempts_literal_)) max_attempts_ = *attempts;
        do_loop = try_count_ < max_attempts_ || max_attempts_ == -1;
        resetChild();
        if (requiresWakeUp() && previous == NodeStatus::IDLE && do_loop) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      }
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::IDLE:
        throwChildReturnedIdle(*this, *child_);
    }
  }

  try_count_ = 0;
  return NodeStatus::FAILURE;
}

void RetryNode::halt() {
  try_count_ = 0;
  DecoratorNode::halt();
}

}  // namespace servotree::bt
