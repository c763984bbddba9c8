// Replaying one part of a demonstration ("grasp", "insert", ...) FlowControl-style: servo to the
// servoed keyframes, replay the recorded relative TCP motion between keyframes, and replay the
// gripper commands. One step per control tick; the caller executes the returned action.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "servotree/servo/demo.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/keyframes.hpp"
#include "servotree/servo/observation.hpp"
#include "servotree/servo/servo_controller.hpp"

namespace servotree::servo {

struct SequenceParams {
  ServoParams servo;
  ThresholdParams thresholds;
  double replay_tolerance_m = 0.001;      // a replayed waypoint is reached within this
  double replay_tolerance_rad = 0.0087;   // and this (0.5 degree)
  double max_replay_step_m = 0.03;        // largest TCP translation per replay command
  double max_replay_step_rad = 0.26;      // largest TCP rotation per replay command (15 degrees)
  int replay_step_limit = 100;            // commands per waypoint before giving up
};

struct PlanItem {
  enum class Kind { Servo, Replay, Gripper } kind;
  std::size_t frame = 0;                      // demo frame servoed to / replayed to / after which
  GripperCommand command = GripperCommand::Open;  // Gripper: the command to give
  double threshold = 0.0;                     // Servo: loss threshold
};

enum class TrackerActionKind {
  MoveTcp,     // move the TCP to T_base_tcp_goal
  SetGripper,  // give `gripper` command
  Wait,        // no command this tick (a servo step had no usable fit); observe again
  Done,        // the part is replayed
  Failed,      // gave up; `reason` says why
};
const char* toString(TrackerActionKind kind);

struct TrackerAction {
  TrackerActionKind kind = TrackerActionKind::Wait;
  Eigen::Isometry3d T_base_tcp_goal = Eigen::Isometry3d::Identity();
  GripperCommand gripper = GripperCommand::Open;
  std::size_t item = 0;            // index into plan()
  std::size_t frame = 0;           // demo frame of that item
  std::string reason;              // for Wait and Failed
  std::optional<ServoStep> servo;  // the servo step behind a servo item's action
};

class SequenceTracker {
 public:
  // Plans the replay of `part` of `demo`. Keyframes come from the demo's flags, or from
  // extractKeyframes when none is flagged; the part's first and last frames are always included.
  // Servoed frames need their images loaded. Throws std::invalid_argument (unknown part, missing
  // images). `demo` and `flow` must outlive the tracker.
  SequenceTracker(const Demonstration& demo, const std::string& part, OpticalFlow& flow,
                  SequenceParams params = {});

  TrackerAction step(const Observation& live);

  const std::vector<PlanItem>& plan() const { return plan_; }
  std::size_t currentItem() const { return current_; }
  bool finished() const { return current_ >= plan_.size() || failed_; }

 private:
  TrackerAction stepItem(const Observation& live);
  void advance();

  const Demonstration* demo_;
  OpticalFlow* flow_;
  SequenceParams params_;
  std::vector<PlanItem> plan_;
  std::size_t current_ = 0;
  bool failed_ = false;
  std::string failure_;
  std::unique_ptr<KeyframeServo> servo_;  // of the current Servo item
  int replay_steps_ = 0;
  bool gripper_sent_ = false;
  // The live TCP pose equivalent to demo frame anchor_frame_, set when a servo item converges;
  // replayed goals are anchor * (T_demo[anchor]^-1 * T_demo[frame]).
  std::optional<Eigen::Isometry3d> anchor_T_base_tcp_;
  std::size_t anchor_frame_ = 0;
};

}  // namespace servotree::servo
