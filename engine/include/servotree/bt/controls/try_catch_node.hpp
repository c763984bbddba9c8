// TryCatch: children 1..N-1 are the "try" block, ticked as a Sequence; the last child is the
// "catch" block, run only when a try child fails (cleanup, a safe retreat). As BehaviorTree.CPP's
// TryCatch: SUCCESS when the whole try block succeeded, FAILURE after the catch child finished,
// whatever it returned.
//   <TryCatch catch_on_halt="true"> <MoveTo/> <Grasp/> <OpenGripper/> </TryCatch>
#pragma once

#include <optional>
#include <utility>

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

/// RUNNING while a try child or the catch child runs. A try child's FAILURE halts and resets the
/// try block and ticks the catch child in the same tick; when the catch child finishes (SUCCESS,
/// FAILURE or SKIPPED) the node returns FAILURE. Skipped try children are stepped over; SKIPPED
/// when all were skipped. With catch_on_halt, being halted while the try block runs ticks the
/// catch child once (halting it if it is still RUNNING) before the node goes IDLE.
class TryCatchNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  /// At least one try child and the catch child.
  static constexpr std::pair<int, int> childrenRange() { return {2, -1}; }

  static PortsList providedPorts() {
    return {InputPort<bool>("catch_on_halt", false,
                            "If true, execute the catch child when the node is halted during the try-block")};
  }

 protected:
  NodeStatus tick() override;
  /// Throws RuntimeError (after halting) if catch_on_halt names an entry that cannot be read,
  /// and passes on what the catch child throws; the node and its children are IDLE either way.
  void halt() override;

 private:
  NodeStatus tickCatch();
  void clear();

  std::size_t current_child_ = 0;  // the next try child
  std::size_t skipped_count_ = 0;  // try children skipped in this run
  bool in_catch_ = false;          // a try child failed; the catch child is what runs now
  std::optional<bool> catch_on_halt_literal_;
};

}  // namespace servotree::bt
