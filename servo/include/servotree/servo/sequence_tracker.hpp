// Replaying one part of a demonstration ("grasp", "insert", ...) FlowControl-style: servo to the
// part's servo targets, replay the recorded TCP motion between them, and replay the gripper
// commands, waiting for the fingers to settle. One step per control tick; the caller executes the
// returned action (a task node, a check). Made to be driven by a ticking node: it never assumes a
// goal was reached, it reads the observed pose; it can be reset and halted; it loads the images of
// a servo target only when it gets there.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "servotree/servo/demo.hpp"
#include "servotree/servo/demo_keyframe.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/keyframes.hpp"
#include "servotree/servo/observation.hpp"
#include "servotree/servo/servo_controller.hpp"

namespace servotree::servo {

struct SequenceParams {
  ServoParams servo;
  ThresholdParams thresholds;
  // Threshold relaxation (ServoParams::relax_*) applies only to keyframes looser than this; a
  // keyframe at a grasp or a release keeps its own tolerance or fails.
  double no_relaxation_at_or_below = kTightKeyframeLoss;
  double replay_tolerance_m = 0.001;      // a replayed waypoint is reached within this
  double replay_tolerance_rad = 0.0087;   // and this (0.5 degree)
  int replay_command_limit = 5;           // commands per waypoint before giving up
  int wait_for_rest_limit = 200;          // ticks an item waits for the arm to come to rest
  // The fingers have settled when the measured width changed less than this over
  // gripper_settle_ticks observations; the gripper gives up after gripper_timeout_ticks.
  double gripper_settled_m = 0.0002;
  int gripper_settle_ticks = 3;
  int gripper_timeout_ticks = 60;
};

struct PlanItem {
  enum class Kind {
    Anchor,   // the part starts where the robot is, without servoing (it continues the last part)
    Servo,    // servo to this frame
    Replay,   // move to this frame's pose (relative to the last converged servo, see below)
    Gripper,  // give `command` and wait for the fingers to settle
  } kind;
  std::size_t frame = 0;                          // demo frame of the item
  GripperCommand command = GripperCommand::kOpen;  // Gripper: the command to give
  double threshold = 0.0;                         // Servo: loss threshold
};
const char* toString(PlanItem::Kind kind);

enum class TrackerActionKind {
  MoveTcp,     // move the TCP to T_base_tcp_goal
  SetGripper,  // give `gripper` command
  Wait,        // no new command this tick (arm still moving, fingers settling, no usable fit)
  Done,        // the part is replayed
  Failed,      // gave up; `reason` says why
};
const char* toString(TrackerActionKind kind);

struct TrackerAction {
  TrackerActionKind kind = TrackerActionKind::Wait;
  Eigen::Isometry3d T_base_tcp_goal = Eigen::Isometry3d::Identity();
  GripperCommand gripper = GripperCommand::kOpen;
  std::size_t item = 0;            // index into plan()
  std::size_t frame = 0;           // demo frame of that item
  std::string reason;              // for Wait and Failed
  std::optional<ServoStep> servo;  // the servo step behind a servo item's action
};

// A servo item that converged: the step that converged (fit, loss, threshold in force) and the
// keyframe's own threshold, kept for reports and for judging how close it really got.
struct ConvergedServo {
  std::size_t item = 0;
  std::size_t frame = 0;
  double base_threshold = 0.0;  // the keyframe's own threshold
  ServoStep step;               // step.threshold: the threshold in force (relaxed or not)
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();  // observed TCP pose then
};

// Gives the images of one demo frame as a servo target; lets a tracker read frames from disk
// when it reaches them instead of holding the whole demo in memory.
using KeyframeSource = std::function<DemoKeyframe(std::size_t frame)>;

class SequenceTracker {
 public:
  // Plans the replay of `part` of `demo`. Servoed frames are the part's frames flagged
  // servo_target; when no frame of the demo is flagged, the part's first frame and every frame
  // before a gripper change.
  // A part whose first frame is not servoed starts where the robot is (Anchor): it continues the
  // part before it. Until a servo item of the part converges, replayed waypoints are the demo's
  // recorded poses in the base frame (the place the part goes to was seen there); after one,
  // they are `anchor * (T_demo[anchor]^-1 * T_demo[frame])` with the anchor the live pose
  // equivalent to the converged frame. `keyframes` gives a servoed frame's images when it is
  // reached; without it they are taken from `demo`, which must then hold them.
  // Throws std::invalid_argument for an unknown part, or a servoed frame whose mask shows the
  // object held in the fingers (a format 1 demo's insert part). `demo` and `flow` must outlive
  // the tracker.
  SequenceTracker(const Demonstration& demo, const std::string& part, OpticalFlow& flow,
                  SequenceParams params = {}, KeyframeSource keyframes = {});

  // One control tick on the latest observation; see TrackerActionKind. A servo item computes
  // a step only on an observation taken at rest (live.arm_at_rest), so a goal still being
  // executed is never mistaken for the pose it leads to.
  TrackerAction step(const Observation& live);

  // The robot refused the last MoveTcp goal (no joint solution, outside the workspace). On the
  // way to a servo target that only shows the object from afar (not the last before a gripper
  // change, where the fingers need the pose itself), the pose that target stands for need not
  // be visited: where the demo started its view can lie beyond the arm's reach when its object
  // lay elsewhere. The servo's last step (on a good fit, or a cautious one on a poor fit or the
  // object's footprint) already says where the demo's object is, so the target counts as reached there (the
  // anchor of the replay, as a converged servo's is, but not in converged()) and the part goes
  // on. Returns whether it did so; otherwise the part fails with `reason`. The same holds for a
  // motion towards such a target that does not come to rest (SequenceParams::wait_for_rest_limit).
  bool goalRefused(const std::string& reason);
  // Servo targets taken as reached by goalRefused so far (their frames).
  const std::vector<std::size_t>& reachedByFit() const { return reached_by_fit_; }

  // Starts the part again from its first item (what a re-ticked node does).
  void reset();
  // Stops where it is: the next step() reports Failed("halted") until reset().
  void halt();

  const std::vector<PlanItem>& plan() const { return plan_; }
  std::size_t currentItem() const { return current_; }
  bool finished() const { return current_ >= plan_.size() || failed_; }
  const std::string& failure() const { return failure_; }
  // Every servo item that converged so far, in order.
  const std::vector<ConvergedServo>& converged() const { return converged_; }
  const Demonstration& demo() const { return *demo_; }

 private:
  TrackerAction stepItem(const Observation& live);
  TrackerAction stepServo(const PlanItem& item, const Observation& live, TrackerAction a);
  TrackerAction stepGripper(const PlanItem& item, const Observation& live, TrackerAction a);
  // Wait while the arm still executes the last goal; Failed after wait_for_rest_limit ticks.
  TrackerAction waitForRest(const PlanItem& item, TrackerAction a);
  Eigen::Isometry3d replayGoal(std::size_t frame) const;
  // goalRefused's way on: the current servo item reached by its last good fit, when it may be.
  bool reachByFit();
  void advance();
  TrackerAction fail(TrackerAction a, const std::string& reason);

  const Demonstration* demo_;
  OpticalFlow* flow_;
  SequenceParams params_;
  KeyframeSource keyframes_;
  std::vector<PlanItem> plan_;
  std::size_t current_ = 0;
  bool failed_ = false;
  std::string failure_;
  std::unique_ptr<KeyframeServo> servo_;  // of the current Servo item
  int item_ticks_ = 0;                    // ticks spent on the current item
  int commands_ = 0;                      // Replay: commands given for the current waypoint
  bool gripper_sent_ = false;
  std::vector<double> gripper_widths_;    // widths observed since the gripper command
  std::optional<Eigen::Isometry3d> anchor_T_base_tcp_;
  std::size_t anchor_frame_ = 0;
  std::vector<ConvergedServo> converged_;
  // Where the current servo item's last step that moved the arm put the target's pose (the
  // live pose times its whole correction).
  std::optional<Eigen::Isometry3d> fitted_target_pose_;
  std::vector<std::size_t> reached_by_fit_;
};

}  // namespace servotree::servo
