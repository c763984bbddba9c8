// FlowControl servoing to one demo keyframe: each step registers the live view against the
// keyframe, turns the fitted motion into a TCP goal (limited to a maximum step) and decides
// whether the keyframe is reached, with a step limit and threshold relaxation so it cannot stall.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "servotree/servo/demo_keyframe.hpp"
#include "servotree/servo/fit_verification.hpp"
#include "servotree/servo/footprint.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/frame_match.hpp"
#include "servotree/servo/observation.hpp"
#include "servotree/servo/servo_loss.hpp"

namespace servotree::servo {

struct ServoParams {
  MatchParams match;            // match.ransac.dof = XyzYaw: gripper-down mode (x, y, z, yaw)
  LossWeights loss;
  double gain = 1.0;            // fraction of the fitted correction commanded per step
  double reversal_gain_factor = 0.5;  // the gain shrinks by this each time the correction reverses
  double min_gain_share = 0.25;       // down to this share of `gain`
  double max_step_m = 0.02;     // largest TCP translation per step
  double max_step_rad = 0.175;  // largest TCP rotation per step (10 degrees)
  // A fit is poor (a failed step, never "converged") below this inlier ratio, above this mean
  // residual, or when it is not of the demo's object: geometry alone can align the demo's
  // object with whatever surface the flow found (a table where the block was). `verify`
  // (fit_verification.hpp) tells them apart by what a new light or a new object colour leaves
  // alone: the colours after an affine colour map fitted on the inliers, the texture's
  // correlation, and the object's shape and surroundings in depth. max_mean_colour_error (raw
  // RGB L2, 0..441) is the former test, refusing every recoloured block and most fits under
  // another light (docs/robustness.md); 0 disables it (the default).
  double min_inlier_ratio = 0.25;
  double max_mean_residual_m = 0.0015;
  double max_mean_colour_error = 0.0;
  bool verify_fit = true;
  FitVerificationParams verify;
  // A fit poor by its inlier ratio or residual alone, with at least this inlier ratio, still
  // moves the arm by cautious_gain of its correction (status Moving, reason "cautious step",
  // never Converged): held still at rest, the arm would see the same view and compute the same
  // poor fit again, while a step changes the view. 0: poor fits never move the arm.
  double cautious_min_inlier_ratio = 0.1;
  double cautious_gain = 0.5;
  int step_limit = 60;                 // steps per keyframe before giving up
  int relax_after_steps = 20;          // steps at the keyframe's own threshold
  double relax_factor_per_step = 1.05; // then the threshold grows by this per step
  double max_threshold = 1.0;          // up to this
  int max_consecutive_fit_failures = 5;
  // The live object to servo to, when the selection found it (its footprint in the base frame,
  // RobustDistance::live_footprint). Blocks of one colour look alike to the flow: a fit that puts
  // the demo's object farther than target_max_offset_m from this object (or no fit) is made
  // again with the flow started on it (locateByShape, similarity at least target_min_similarity), and that
  // match is used when it puts the object there. A fit on the target is not refused for its
  // appearance (FitVerificationParams' colour and texture tests), only for its geometry. When
  // the fit is poor all the same (a print the flow cannot follow from afar), the arm takes a
  // cautious step by the footprints alone: the demo's TCP pose moved with its object onto the
  // target, never convergence.
  // Match the shape of the scene in depth as well (matchFrameByGeometry), and take that fit
  // when it is good by its geometry alone (and lands on target_object, when there is one) while
  // the grey image's is not; or when the two agree on the turn (within geometry_agreement_rad)
  // but not on the place: apart by more than geometry_agreement_m and at most
  // geometry_max_correction_m. Another light turns a block's shading and moves the hand's
  // shadow over it, a new colour or print changes the grey image: the flow on it then follows
  // neither, or swings a few millimetres about the keyframe, while the shape in depth is the
  // demo's. Otherwise the grey image's fit is kept: on a print it is the more precise (0.01 mm
  // against 0.04 mm above a block, servo-check), it alone sees a disc's turn, and where the two
  // differ by centimetres the shape has found another outline like the demo's. false: the
  // grey image only.
  bool match_geometry = true;
  double geometry_agreement_m = 0.002;
  double geometry_agreement_rad = 0.026;  // 1.5 degrees
  double geometry_max_correction_m = 0.01;
  std::optional<Footprint> target_object;
  double target_max_offset_m = 0.01;
  double target_min_similarity = 0.05;  // the target is known: any likeness places it
  FootprintParams footprint;

  // The forward-backward check drops flow that the backward pass does not confirm: along the
  // object's outline it is pulled towards the table's or the fingers' motion, which biased the
  // converged yaw by up to 1.5 degrees with the block turned against the table (servo-check
  // --parts on development scenes); it costs a second flow computation per servo step.
  // Where it finds the flow lost (a block centimetres away and turned by tens of degrees from
  // where the selected demo saw it), the servo first locates the block (locate_when_lost).
  ServoParams() {
    match.ransac.dof = FitDof::XyzYaw;
    match.check_consistency = true;
    match.locate_when_lost = true;
  }
};

enum class ServoStatus {
  Moving,     // goal given, keyframe not reached yet
  Converged,  // loss below the (possibly relaxed) threshold on a good fit
  FitFailed,  // no usable fit this step (reason given); no goal, hold still and observe again
  Failed,     // gave up: step limit or too many failed fits in a row (reason given)
};
const char* toString(ServoStatus status);

struct ServoStep {
  ServoStatus status = ServoStatus::FitFailed;
  std::optional<Eigen::Isometry3d> T_base_tcp_goal;  // Moving / Converged: where to move the TCP
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();  // fitted A (unlimited)
  std::optional<double> loss;   // of the fitted correction, when there is a fit
  double threshold = 0.0;       // threshold in force this step
  int step = 0;                 // 1 for the first step towards this keyframe
  std::string reason;           // why FitFailed / Failed
  bool by_geometry = false;     // the fit came from the match on depth (ServoParams::match_geometry)
  FrameMatch match;             // flow, correspondences and fit, for diagnostics
};

class KeyframeServo {
 public:
  // Servo to `target`, reached when the loss falls below `threshold`. `flow` must outlive this.
  KeyframeServo(DemoKeyframe target, double threshold, OpticalFlow& flow, ServoParams params = {});

  // One control step. After Converged or Failed, further calls keep returning the same status
  // until reset(). Throws std::invalid_argument if the observation's images do not match its
  // intrinsics or the keyframe's size.
  ServoStep step(const Observation& live);
  void reset();

  const DemoKeyframe& target() const { return target_; }
  double baseThreshold() const { return threshold_; }
  // Threshold in force at step number `step` (1-based), after relaxation.
  double thresholdAt(int step) const;

 private:
  DemoKeyframe target_;
  double threshold_;
  OpticalFlow* flow_;
  ServoParams params_;
  // The problem with `match` as a servo fit ("" when good); `cautious`: poor by its inlier ratio
  // or residual alone, good for a cautious step. `appearance`: the match was made on the grey
  // image, so its appearance may be tested (never on the target the selection found).
  std::string judge(const Observation& live, const FrameMatch& match, bool on_target, bool appearance,
                    bool& cautious) const;
  // Whether the shape's fit corrects the grey image's place (ServoParams::geometry_agreement_*,
  // geometry_max_correction_m).
  bool shapeCorrects(const FrameMatch& grey, const FrameMatch& shape) const;
  // Whether the match's fit puts the demo's object within target_max_offset_m of params_.target_object.
  bool fitOnTarget(const Observation& live, const FrameMatch& match);
  // The match started on params_.target_object when the plain one strayed from it; whether the
  // match (either) puts the demo's object on the target.
  bool keepToTarget(const Observation& live, FrameMatch& match);
  // The correction that puts the TCP where the demo's was, moved with the demo's object onto
  // params_.target_object (their footprints' turn and shift); none without footprints.
  std::optional<Eigen::Isometry3d> shapeCorrection(const Observation& live);
  // The keyframe's object footprint (computed once); null when its mask and depth give none.
  const Footprint* keyframeFootprint();
  // params_.target_object in the live view by shape (locateByShape), preferring the last turn
  // used, which it then remembers.
  std::optional<ShapeLocation> locateTarget(const Observation& live);

  int steps_ = 0;
  int consecutive_fit_failures_ = 0;
  std::optional<std::optional<Footprint>> keyframe_footprint_;  // demoFootprint(target_), once computed
  double last_turn_rad_ = 0.0;
  std::optional<Eigen::Isometry3d> last_correction_;  // of the last step that moved on a good fit
  double damping_ = 1.0;  // share of params_.gain in force (shrunk by reversals)  // the footprint turn used last (locateByShape's preferred turn)
  std::optional<ServoStatus> finished_;
  std::string finished_reason_;
};

}  // namespace servotree::servo
