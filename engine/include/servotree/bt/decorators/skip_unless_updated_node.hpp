// SkipUnlessUpdated (and WaitValueUpdate): ticks the child only if the blackboard entry
// `entry` was written since the last check (the first check counts if it was ever written);
// otherwise returns SKIPPED (WaitValueUpdate: RUNNING). A running child is always resumed.
#pragma once

#include <cstdint>
#include <string>

#include "servotree/bt/decorator_node.hpp"

namespace servotree::bt {

class EntryUpdatedDecorator : public DecoratorNode {
 public:
  /// `if_not_updated`: what to return when the entry did not change (SKIPPED or RUNNING).
  /// Throws LogicError if the port `entry` is missing or empty.
  EntryUpdatedDecorator(std::string name, NodeConfig config, NodeStatus if_not_updated);

  static PortsList providedPorts() { return {InputPort<Any>("entry", "Entry to check")}; }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::string entry_key_;
  std::uint64_t sequence_id_ = 0;
  bool still_executing_child_ = false;
  NodeStatus if_not_updated_;
};

}  // namespace servotree::bt
