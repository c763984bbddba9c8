// Drives a servo::SequenceTracker on a robot::Robot, one control tick at a time: observe, let
// the tracker decide, execute its action (TCP goal, gripper command), let one control period
// pass. The one loop behind the ServoToFrame-family nodes and the simulation's replay checks.
#pragma once

#include <string>

#include "servotree/robot/robot.hpp"
#include "servotree/servo/sequence_tracker.hpp"

namespace servotree::nodes {

/// What one tick did.
struct DriverTick {
  servo::TrackerAction action;  ///< the tracker's decision this tick
  robot::MotionReport motion;   ///< the robot's report after the control period
  /// Set when the tick ends the part unsuccessfully: the tracker failed, or the robot refused a
  /// goal (outside the workspace, no joint solution), faulted or was blocked by contact.
  std::string error;
  bool done() const { return action.kind == servo::TrackerActionKind::Done; }
  bool failed() const { return !error.empty(); }
};

class TrackerDriver {
 public:
  /// `robot` and `tracker` must outlive the driver.
  TrackerDriver(robot::Robot& robot, servo::SequenceTracker& tracker);

  /// One control tick. After done() or failed(), further ticks repeat that outcome without
  /// moving the robot.
  DriverTick tick();

  /// Stops the arm and the tracker (a halted node).
  void halt();

  /// Control ticks so far.
  int ticks() const { return ticks_; }

 private:
  robot::Robot* robot_;
  servo::SequenceTracker* tracker_;
  robot::MotionReport last_motion_;
  std::string error_;
  int ticks_ = 0;
};

}  // namespace servotree::nodes
