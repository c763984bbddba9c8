#include "servotree/nodes/tracker_driver.hpp"


namespace servotree::nodes {

TrackerDriver::TrackerDriver(robot::Robot& robot, servo::SequenceTracker& tracker)
    : robot_(&robot), tracker_(&tracker) {}

void TrackerDriver::halt() {
  robot_->halt();
  tracker_->halt();
}

DriverTick TrackerDriver::tick() {
  DriverTick t;
  t.motion = last_motion_;
  if (!error_.empty()) {
    t.action.kind = servo::TrackerActionKind::Failed;
    t.error = error_;
    return t;
  }
  t.action = tracker_->step(robot_->observe());
  switch (t.action.kind) {
    case servo::TrackerActionKind::Done: return t;
    case servo::TrackerActionKind::Failed:
      error_ = t.action.reason;
      t.error = error_;
      return t;
    case servo::TrackerActionKind::MoveTcp: {
      const robot::CommandResult c = robot_->commandTcp(robot::TcpTarget::fullPose(t.action.T_base_tcp_goal));
      if (c) break;
      // Nothing moves; the tracker may go on past a servo target that was only a view.
      if (tracker_->goalRefused("goal refused: " + c.error)) break;
      error_ = tracker_->failure();
      robot_->halt();
      t.error = error_;
      return t;
    }
    case servo::TrackerActionKind::SetGripper:
      robot_->commandGripper(t.action.gripper);
      break;
    case servo::TrackerActionKind::Wait: break;
  }
  last_motion_ = robot_->advance();
  ++ticks_;
  t.motion = last_motion_;
  if (last_motion_.state == robot::MotionState::kFault || last_motion_.state == robot::MotionState::kBlocked) {
    error_ = std::string("robot ") + robot::toString(last_motion_.state) + ": " + last_motion_.message;
    tracker_->halt();
    t.error = error_;
  }
  return t;
}

}  // namespace servotree::nodes
