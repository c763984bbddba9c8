#include "servotree/servo/sequence_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>


namespace servotree::servo {

const char* toString(PlanItem::Kind kind) {
  switch (kind) {
    case PlanItem::Kind::Anchor: return "anchor";
    case PlanItem::Kind::Servo: return "servo";
    case PlanItem::Kind::Replay: return "replay";
    case PlanItem::Kind::Gripper: return "gripper";
  }
  return "unknown";
}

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

namespace {

// A demo whose recorder flagged servo targets says where precision matters in every part: a
// part without a flag (a retreat) is replayed, never servoed.
std::vector<std::size_t> servoedFrames(const Demonstration& demo, const std::vector<std::size_t>& frames) {
  std::vector<std::size_t> flagged;
  for (std::size_t k : frames)
    if (demo.frames[k].servo_target) flagged.push_back(k);
  const bool demo_has_flags =
      std::any_of(demo.frames.begin(), demo.frames.end(), [](const DemoFrame& f) { return f.servo_target; });
  if (demo_has_flags) return flagged;
  std::vector<std::size_t> by_rule{frames.front()};
  for (std::size_t k : frames)
    if (k != frames.front() && isBeforeGripperChange(demo, k)) by_rule.push_back(k);
  return by_rule;
}

}  // namespace

SequenceTracker::SequenceTracker(const Demonstration& demo, const std::string& part, OpticalFlow& flow,
                                 SequenceParams params, KeyframeSource keyframes)
    : demo_(&demo), flow_(&flow), params_(std::move(params)), keyframes_(std::move(keyframes)) {
  const std::vector<std::size_t> frames = partFrames(demo, part);
  const std::vector<std::size_t> servoed = servoedFrames(demo, frames);
  for (std::size_t k : servoed) {
    const DemoFrame& f = demo.frames[k];
    if (f.gripper_command == GripperCommand::kClose && f.mask_anchor == MaskAnchor::Object)
      throw std::invalid_argument("demo '" + demo.name + "' frame " + std::to_string(k) + " (part '" + part +
                                  "'): its mask shows the object held in the fingers, which moves with the camera, so "
                                  "it cannot be servoed to; record the demo again (format 2 masks the place instead)");
  }
  std::vector<std::size_t> flagged = demo.keyframeIndices();
  if (flagged.empty()) flagged = extractKeyframes(demo);
  std::set<std::size_t> keys{frames.front(), frames.back()};
  keys.insert(servoed.begin(), servoed.end());
  for (std::size_t k : flagged)
    if (std::binary_search(frames.begin(), frames.end(), k)) keys.insert(k);

  for (std::size_t k : keys) {
    const bool is_servoed = std::find(servoed.begin(), servoed.end(), k) != servoed.end();
    if (k == frames.front() && !is_servoed) {
      plan_.push_back({PlanItem::Kind::Anchor, k});
    } else if (is_servoed) {
      // A later servo target is first approached by replay, then servoed to precisely.
      if (k != frames.front()) plan_.push_back({PlanItem::Kind::Replay, k});
      plan_.push_back({PlanItem::Kind::Servo, k, GripperCommand::kOpen, keyframeThreshold(demo, k, params_.thresholds)});
      // The converged step's last small correction is executed before the fingers move.
      if (isBeforeGripperChange(demo, k)) plan_.push_back({PlanItem::Kind::Replay, k});
      if (!keyframes_) DemoKeyframe::fromDemo(demo, k);  // checks now that its images are loaded
    } else {
      plan_.push_back({PlanItem::Kind::Replay, k});
    }
    if (isBeforeGripperChange(demo, k)) plan_.push_back({PlanItem::Kind::Gripper, k, demo.frames[k + 1].gripper_command});
  }
}

void SequenceTracker::advance() {
  ++current_;
  servo_.reset();
  fitted_target_pose_.reset();
  item_ticks_ = 0;
  commands_ = 0;
  gripper_sent_ = false;
  gripper_widths_.clear();
}

void SequenceTracker::reset() {
  current_ = 0;
  failed_ = false;
  failure_.clear();
  servo_.reset();
  item_ticks_ = 0;
  commands_ = 0;
  gripper_sent_ = false;
  gripper_widths_.clear();
  anchor_T_base_tcp_.reset();
  converged_.clear();
  fitted_target_pose_.reset();
  reached_by_fit_.clear();
}

void SequenceTracker::halt() {
  servo_.reset();
  if (!finished()) {
    failed_ = true;
    failure_ = "halted";
  }
}

bool SequenceTracker::reachByFit() {
  const bool on_the_way = current_ < plan_.size() && plan_[current_].kind == PlanItem::Kind::Servo &&
                          !isBeforeGripperChange(*demo_, plan_[current_].frame);
  if (!on_the_way || !fitted_target_pose_) return false;
  anchor_T_base_tcp_ = fitted_target_pose_;
  anchor_frame_ = plan_[current_].frame;
  reached_by_fit_.push_back(plan_[current_].frame);
  advance();
  return true;
}

bool SequenceTracker::goalRefused(const std::string& reason) {
  if (reachByFit()) return true;
  failed_ = true;
  failure_ = reason;
  servo_.reset();
  return false;
}

TrackerAction SequenceTracker::fail(TrackerAction a, const std::string& reason) {
  failed_ = true;
  failure_ = reason;
  a.kind = TrackerActionKind::Failed;
  a.reason = reason;
  return a;
}

TrackerAction SequenceTracker::step(const Observation& live) {
  // Items that finish without a command (a reached waypoint, a converged servo, an anchor)
  // hand over to the next item in the same tick.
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

Eigen::Isometry3d SequenceTracker::replayGoal(std::size_t frame) const {
  const Eigen::Isometry3d& T_demo = demo_->frames[frame].T_base_tcp;
  if (!anchor_T_base_tcp_) return T_demo;
  return *anchor_T_base_tcp_ * (demo_->frames[anchor_frame_].T_base_tcp.inverse() * T_demo);
}

TrackerAction SequenceTracker::stepItem(const Observation& live) {
  const PlanItem& item = plan_[current_];
  TrackerAction a;
  a.item = current_;
  a.frame = item.frame;
  ++item_ticks_;

  switch (item.kind) {
    case PlanItem::Kind::Anchor:
      // The part goes on from where the last one ended; until one of its servo targets
      // converges, the demo's own poses are the best guess of where its place is.
      advance();
      return a;
    case PlanItem::Kind::Gripper: return stepGripper(item, live, a);
    case PlanItem::Kind::Replay: {
      // The waypoint is commanded whole (the robot moves there in a straight line at its own
      // speed limit) and again only once the arm is at rest short of it.
      if (!live.arm_at_rest && commands_ > 0) return waitForRest(item, a);
      const Eigen::Isometry3d goal = replayGoal(item.frame);
      const Eigen::Isometry3d delta = live.T_base_tcp.inverse() * goal;
      if (delta.translation().norm() <= params_.replay_tolerance_m &&
          Eigen::AngleAxisd(delta.linear()).angle() <= params_.replay_tolerance_rad) {
        advance();
        return a;
      }
      if (commands_ >= params_.replay_command_limit)
        return fail(a, "demo '" + demo_->name + "' frame " + std::to_string(item.frame) +
                           ": replayed waypoint not reached after " + std::to_string(commands_) + " commands (" +
                           std::to_string(delta.translation().norm() * 1000.0) + " mm away)");
      ++commands_;
      a.kind = TrackerActionKind::MoveTcp;
      a.T_base_tcp_goal = goal;
      return a;
    }
    case PlanItem::Kind::Servo: return stepServo(item, live, a);
  }
  return fail(a, "unknown plan item");
}

TrackerAction SequenceTracker::stepGripper(const PlanItem& item, const Observation& live, TrackerAction a) {
  if (!gripper_sent_) {
    gripper_sent_ = true;
    a.kind = TrackerActionKind::SetGripper;
    a.gripper = item.command;
    return a;
  }
  gripper_widths_.push_back(live.gripper_width_m);
  const std::size_t n = gripper_widths_.size();
  const std::size_t window = static_cast<std::size_t>(std::max(1, params_.gripper_settle_ticks));
  if (n > window) {
    const auto first = gripper_widths_.end() - static_cast<std::ptrdiff_t>(window) - 1;
    const auto [lo, hi] = std::minmax_element(first, gripper_widths_.end());
    if (*hi - *lo < params_.gripper_settled_m) {
      advance();
      return a;
    }
  }
  if (item_ticks_ > params_.gripper_timeout_ticks)
    return fail(a, "demo '" + demo_->name + "' frame " + std::to_string(item.frame) + ": gripper " +
                       toString(item.command) + " did not settle in " + std::to_string(params_.gripper_timeout_ticks) +
                       " ticks");
  a.kind = TrackerActionKind::Wait;
  a.reason = "fingers moving";
  return a;
}

TrackerAction SequenceTracker::waitForRest(const PlanItem& item, TrackerAction a) {
  if (item_ticks_ > params_.wait_for_rest_limit) {
    // Towards a view at the edge of the arm's reach the joints slow down and the motion does
    // not end: as for a refused goal, the last good fit says where the view is.
    if (reachByFit()) return a;
    return fail(a, "demo '" + demo_->name + "' frame " + std::to_string(item.frame) + ": the arm did not come to rest in " +
                       std::to_string(params_.wait_for_rest_limit) + " ticks");
  }
  a.kind = TrackerActionKind::Wait;
  a.reason = "arm moving";
  return a;
}

TrackerAction SequenceTracker::stepServo(const PlanItem& item, const Observation& live, TrackerAction a) {
  if (!live.arm_at_rest) return waitForRest(item, a);
  if (!servo_) {
    ServoParams servo_params = params_.servo;
    if (item.threshold <= params_.no_relaxation_at_or_below + 1e-12) servo_params.max_threshold = item.threshold;
    DemoKeyframe target = keyframes_ ? keyframes_(item.frame) : DemoKeyframe::fromDemo(*demo_, item.frame);
    servo_ = std::make_unique<KeyframeServo>(std::move(target), item.threshold, *flow_, servo_params);
  }
  ServoStep s = servo_->step(live);
  switch (s.status) {
    case ServoStatus::Converged: {
      anchor_T_base_tcp_ = live.T_base_tcp * s.correction;
      anchor_frame_ = item.frame;
      converged_.push_back({current_, item.frame, item.threshold, s, live.T_base_tcp});
      advance();
      return a;
    }
    case ServoStatus::Moving:
      fitted_target_pose_ = live.T_base_tcp * s.correction;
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
      return fail(a, reason);
    }
  }
  return fail(a, "unknown servo status");
}

}  // namespace servotree::servo
