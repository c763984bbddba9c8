// WasEntryUpdated, as BehaviorTree.CPP v4's EntryUpdatedAction.
#include "servotree/bt/actions/was_entry_updated_node.hpp"

#include "node_helpers.hpp"

namespace servotree::bt {

EntryUpdatedAction::EntryUpdatedAction(std::string name, NodeConfig config)
    : SyncActionNode(std::move(name), std::move(config)), entry_key_(entryKeyOf(*this)) {}

NodeStatus EntryUpdatedAction::tick() {
  auto entry = config().blackboard->getEntry(entry_key_);
  if (!entry) return NodeStatus::FAILURE;
  std::uint64_t current_id;
  {
    std::lock_guard<std::mutex> lock(entry->mutex);
    current_id = entry->sequence_id;
  }
  const std::uint64_t previous_id = sequence_id_;
  sequence_id_ = current_id;
  return current_id != previous_id ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace servotree::bt
