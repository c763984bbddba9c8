// Repeat, as BehaviorTree.CPP v4's RepeatNode.
#include "servotree/bt/decorators/repeat_node.hpp"

#include "node_helpers.hpp"
#include "port_cache.hpp"

namespace servotree::bt {

NodeStatus RepeatNode::tick() {
  num_cycles_ = readCachedInput<int>(*this, "num_cycles", num_cycles_literal_).value();
  bool do_loop = repeat_count_ < num_cycles_ || num_cycles_ == -1;
  setStatus(NodeStatus::RUNNING);

  while (do_loop) {
    const NodeStatus previous = child_->status();
    const NodeStatus child_status = child_->executeTick();
    switch (child_status) {
      case NodeStatus::SUCCESS:
        ++repeat_count_;
        do_loop = repeat_count_ < num_cycles_ || num_cycles_ == -1;
        resetChild();
        // A child that finished within this tick: yield between cycles (see the header).
        if (requiresWakeUp() && previous == NodeStatus::IDLE && do_loop) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::FAILURE:
        repeat_count_ = 0;
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
        // Skipped too, keeping the count; the child is reset so it can be skipped again.
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::IDLE:
        throwChildReturnedIdle(*this, *child_);
    }
  }

  repeat_count_ = 0;
  return NodeStatus::SUCCESS;
}

void RepeatNode::halt() {
  repeat_count_ = 0;
  DecoratorNode::halt();
}

}  // namespace servotree::bt
