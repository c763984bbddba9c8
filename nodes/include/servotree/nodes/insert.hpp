// Insert: carries the held block to its place by replaying the demonstration's "insert" part
// (which ends with the gripper opening), then backs off: the demo's "retreat" part when it has
// one, else straight up. See docs/nodes.md.
#pragma once

#include <memory>
#include <optional>

#include "servotree/nodes/task_node.hpp"
#include "servotree/nodes/tracker_driver.hpp"

namespace servotree::nodes {

/// SUCCESS once the fingers opened and the TCP retreated. FAILURE (with `reason`) when the
/// measured width says the block left the fingers before the release ("dropped while carrying
/// (width X mm)"), or as ServoToFrame fails (tracker, robot, timeout per part). Halting it stops
/// the arm. An unknown demo or one without an "insert" part throws bt::RuntimeError.
class Insert : public TaskNode<bt::StatefulActionNode> {
 public:
  Insert(const std::string& name, bt::NodeConfig config, TaskContextPtr context);
  ~Insert() override;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription =
      "Replays a demonstration's insert part (ending with the release), then retreats.";

 protected:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

 private:
  enum class Phase { Insert, Retreat, BackOff };
  class WatchedRobot;
  bt::NodeStatus stepPart();
  bt::NodeStatus stepBackOff();
  bt::NodeStatus finish();
  void startPart(const std::string& part);

  std::string demo_;
  std::size_t index_ = 0;
  bool has_retreat_ = false;
  double back_off_m_ = 0.08;
  Phase phase_ = Phase::Insert;
  bool released_ = false;
  int phase_ticks_ = 0;
  int total_ticks_ = 0;
  std::unique_ptr<WatchedRobot> watched_;
  std::unique_ptr<servo::SequenceTracker> tracker_;
  std::unique_ptr<TrackerDriver> driver_;
};

}  // namespace servotree::nodes
