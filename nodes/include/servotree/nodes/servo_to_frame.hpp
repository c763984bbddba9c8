// ServoToFrame: replays one part of a demonstration (FlowControl-style servoing to its servo
// targets, recorded motion between them, its gripper commands) through a SequenceTracker and a
// TrackerDriver, one control step per tick. See docs/nodes.md.
#pragma once

#include <memory>

#include "servotree/nodes/task_node.hpp"
#include "servotree/nodes/tracker_driver.hpp"

namespace servotree::nodes {

/// SUCCESS when the part is replayed; FAILURE (with `reason`) when the tracker gives up, the
/// robot refuses a goal, is blocked or faults, or TaskContext::max_ticks_per_node ticks pass.
/// Halting it stops the arm. An unknown demo or a part the demo lacks throws bt::RuntimeError.
class ServoToFrame : public TaskNode<bt::StatefulActionNode> {
 public:
  using TaskNode::TaskNode;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription =
      "Replays one part of a demonstration by visual servoing, one control step per tick.";

 protected:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

 private:
  std::string demo_, part_;
  std::unique_ptr<servo::SequenceTracker> tracker_;
  std::unique_ptr<TrackerDriver> driver_;
};

}  // namespace servotree::nodes
