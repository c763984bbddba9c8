// TryCatch, as BehaviorTree.CPP's TryCatchNode.
#include "servotree/bt/controls/try_catch_node.hpp"

#include "node_helpers.hpp"
#include "port_cache.hpp"

namespace servotree::bt {

NodeStatus TryCatchNode::tick() {
  // The loader enforces childrenRange(); a node assembled in C++ is checked here.
  if (children_.size() < 2)
    throw LogicError(describe() + ": TryCatch needs at least 2 children (try block and catch), it has " +
                     std::to_string(children_.size()));
  if (!isStatusActive(status())) clear();
  setStatus(NodeStatus::RUNNING);
  if (in_catch_) return tickCatch();

  const std::size_t try_count = children_.size() - 1;
  while (current_child_ < try_count) {
    TreeNode* child = children_[current_child_];
    switch (child->executeTick()) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        // The try block goes back to IDLE before the cleanup starts, and the cleanup starts in
        // this same tick, so nothing else runs between the failure and its handling.
        resetChildren();
        current_child_ = 0;
        in_catch_ = true;
        return tickCatch();
      case NodeStatus::SUCCESS:
        ++current_child_;
        break;
      case NodeStatus::SKIPPED:
        ++current_child_;
        ++skipped_count_;
        break;
      case NodeStatus::IDLE:
        throwChildReturnedIdle(*this, *child);
    }
  }

  const bool all_skipped = skipped_count_ == try_count;
  resetChildren();
  clear();
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

NodeStatus TryCatchNode::tickCatch() {
  TreeNode* catch_child = children_.back();
  const NodeStatus status = catch_child->executeTick();
  if (status == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  if (status == NodeStatus::IDLE) throwChildReturnedIdle(*this, *catch_child);
  // The try block failed: that is the result, however the cleanup went.
  resetChildren();
  clear();
  return NodeStatus::FAILURE;
}

void TryCatchNode::halt() {
  // Halted while the catch child runs: it is halted like any running child, not started again.
  const bool try_block_active = !in_catch_ && isStatusActive(status());
  const Expected<bool> catch_on_halt =
      try_block_active ? readCachedInput<bool>(*this, "catch_on_halt", catch_on_halt_literal_) : Expected<bool>(false);

  if (try_block_active && catch_on_halt.value_or(false)) {
    try {
      const std::size_t catch_index = children_.size() - 1;
      for (std::size_t i = 0; i < catch_index; ++i) haltChild(i);
      // One tick of cleanup: a halt must return, so a catch child still RUNNING is halted too.
      if (children_[catch_index]->executeTick() == NodeStatus::RUNNING) haltChild(catch_index);
    } catch (...) {
      clear();
      ControlNode::halt();
      throw;
    }
  }
  clear();
  ControlNode::halt();
  if (!catch_on_halt)
    throw RuntimeError(catch_on_halt.error() + "; the try block was halted without running the catch child");
}

void TryCatchNode::clear() {
  current_child_ = 0;
  skipped_count_ = 0;
  in_catch_ = false;
}

}  // namespace servotree::bt
