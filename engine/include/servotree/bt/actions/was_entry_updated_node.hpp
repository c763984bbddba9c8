// WasEntryUpdated: SUCCESS if the blackboard entry `entry` was written since this node last
// checked it (the first check: if it was ever written); FAILURE if not, or if it is absent.
#pragma once

#include <cstdint>
#include <string>

#include "servotree/bt/action_node.hpp"

namespace servotree::bt {

class EntryUpdatedAction : public SyncActionNode {
 public:
  /// Throws LogicError if the port `entry` is missing or empty.
  EntryUpdatedAction(std::string name, NodeConfig config);

  static PortsList providedPorts() { return {InputPort<Any>("entry", "Entry to check")}; }

 protected:
  NodeStatus tick() override;

 private:
  std::string entry_key_;
  std::uint64_t sequence_id_ = 0;
};

}  // namespace servotree::bt
