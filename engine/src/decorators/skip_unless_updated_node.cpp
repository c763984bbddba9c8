// SkipUnlessUpdated / WaitValueUpdate, as BehaviorTree.CPP v4's EntryUpdatedDecorator, except
// that halt() also halts a running child (BehaviorTree.CPP's leaves it running).
#include "servotree/bt/decorators/skip_unless_updated_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

EntryUpdatedDecorator::EntryUpdatedDecorator(std::string name, NodeConfig config, NodeStatus if_not_updated)
    : DecoratorNode(std::move(name), std::move(config)), entry_key_(entryKeyOf(*this)), if_not_updated_(if_not_updated) {}

NodeStatus EntryUpdatedDecorator::tick() {
  if (!still_executing_child_) {
    auto entry = config().blackboard->getEntry(entry_key_);
    if (!entry) return if_not_updated_;
    std::uint64_t current_id;
    {
      std::lock_guard<std::mutex> lock(entry->mutex);
      current_id = entry->sequence_id;
    }
    const std::uint64_t previous_id = sequence_id_;
    sequence_id_ = current_id;
    if (current_id == previous_id) return if_not_updated_;
  }
  const NodeStatus child_status = child_->executeTick();
  still_executing_child_ = child_status == NodeStatus::RUNNING;
  return child_status;
}

void EntryUpdatedDecorator::halt() {
  still_executing_child_ = false;
  DecoratorNode::halt();
}

}  // namespace servotree::bt
