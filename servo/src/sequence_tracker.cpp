#include "servotree/servo/sequence_tracker.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "servotree/servo/step_limit.hpp"

namespace servotree::servo {

const char* toString(TrackerActionKind kind) {
  switch (kind) {
    case TrackerActionKind::MoveTcp: return "move";
    case TrackerActionKind::SetGripper: return "gripper";
    case TrackerActionKind::Wait: return "wait";
    case TrackerActionKind::Done: return "done";
    case TrackerActionKind::Failed: return "failed";
  }
  return "unknown";
}

SequenceTracker::SequenceTracker(const Demonstration& demo, const std::string& part, OpticalFlow& flow,
                                 SequenceParams params)
    : demo_(&demo), flow_(&flow), params_(std::move(params)) {
  const std::vector<std::size_t> frames = partFrames(demo, part);
  std::vector<std::size_t> flagged = demo.keyframeIndices();
  if (flagged.empty()) flagged = extractKeyframes(demo);
  std::set<std::size_t> keys{frames.front(), frames.back()};
  for (std::size_t k : flagged)
    if (std::binary_search(frames.begin(), frames.end(), k)) keys.insert(k);

  for (std::size_t k : keys) {
    const bool servoed = k == frames.front() || isBeforeGripperChange(demo, k);
    if (servoed) {
      // A later servoed keyframe is first approached by replay, then servoed to precisely.
      if (k != frames.front()) plan_.push_back({PlanItem::Kind::Replay, k});
      plan_.push_back({PlanItem::Kind::Servo, k, GripperCommand::Open, keyframeThreshold(demo, k, params_.thresholds)});
      DemoKeyframe::fromDemo(demo, k);  // checks now that its images are loaded
    } else {
      plan_.push_back({PlanItem::Kind::Replay, k});
    }
    if (isBeforeGripperChange(demo, k))
      plan_.push_back({PlanItem::Kind::Gripper, k, demo.frames[k + 1].gripper_command});
  }
}

void SequenceTracker::advance() {
  ++current_;
  servo_.reset();
  replay_steps_ = 0;
  gripper_sent_ = false;
}

TrackerAction SequenceTracker::step(const Observation& live) {
  // Items that finish without a command (a reached waypoint, a converged servo) hand over to
  // the next item in the same tick.
  for (;;) {
    if (failed_) {
      TrackerAction a;
      a.kind = TrackerActionKind::Failed;
      a.reason = failure_;
      a.item = current_;
      return a;
    }
    if (current_ >= plan_.size()) {
      TrackerAction a;
      a.kind = TrackerActionKind::Done;
      a.item = current_;
      return a;
    }
    const std::size_t before = current_;
    TrackerAction a = stepItem(live);
    if (current_ == before || a.kind == TrackerActionKind::Failed) return a;
  }
}

TrackerAction SequenceTracker::stepItem(const Observation& live) {
  const PlanItem& item = plan_[current_];
  TrackerAction a;
  a.item = current_;
  a.frame = item.frame;
  const auto fail = [&](const std::string& reason) {
    failed_ = true;
    failure_ = reason;
    a.kind = TrackerActionKind::Failed;
    a.reason = reason;
    return a;
  };

  switch (item.kind) {
    case PlanItem::Kind::Gripper: {
      if (gripper_sent_) {
        advance();
        return a;
      }
      gripper_sent_ = true;
      a.kind = TrackerActionKind::SetGripper;
      a.gripper = item.command;
      return a;
    }
    case PlanItem::Kind::Replay: {
      if (!anchor_T_base_tcp_) return fail("replay of frame " + std::to_string(item.frame) + " before any servoed keyframe");
      const Eigen::Isometry3d goal = *anchor_T_base_tcp_ * (demo_->frames[anchor_frame_].T_base_tcp.inverse() *
                                                            demo_->frames[item.frame].T_base_tcp);
      const Eigen::Isometry3d delta = live.T_base_tcp.inverse() * goal;
      if (delta.translation().norm() <= params_.replay_tolerance_m &&
          Eigen::AngleAxisd(delta.linear()).angle() <= params_.replay_tolerance_rad) {
        advance();
        return a;
      }
      if (++replay_steps_ > params_.replay_step_limit)
        return fail("demo '" + demo_->name + "' frame " + std::to_string(item.frame) + ": replayed waypoint not reached in " +
                    std::to_string(params_.replay_step_limit) + " commands");
      a.kind = TrackerActionKind::MoveTcp;
      a.T_base_tcp_goal = live.T_base_tcp * limitStep(delta, params_.max_replay_step_m, params_.max_replay_step_rad);
      return a;
    }
    case PlanItem::Kind::Servo: {
      if (!servo_)
        servo_ = std::make_unique<KeyframeServo>(DemoKeyframe::fromDemo(*demo_, item.frame), item.threshold, *flow_,
                                                 params_.servo);
      ServoStep s = servo_->step(live);
      switch (s.status) {
        case ServoStatus::Converged:
          anchor_T_base_tcp_ = live.T_base_tcp * s.correction;
          anchor_frame_ = item.frame;
          advance();
          return a;
        case ServoStatus::Moving:
          a.kind = TrackerActionKind::MoveTcp;
          a.T_base_tcp_goal = *s.T_base_tcp_goal;
          a.servo = std::move(s);
          return a;
        case ServoStatus::FitFailed:
          a.kind = TrackerActionKind::Wait;
          a.reason = s.reason;
          a.servo = std::move(s);
          return a;
        case ServoStatus::Failed: {
          const std::string reason = s.reason;
          a.servo = std::move(s);
          return fail(reason);
        }
      }
    }
  }
  return fail("unknown plan item");
}

}  // namespace servotree::servo
