// The closed-loop servo check in the simulation: from a demonstration's first servoed
// keyframe, the TCP displaced by a seeded offset, FlowControl servoing (servo::KeyframeServo)
// through the Robot interface brings it back; the final TCP error to the keyframe's recorded
// pose is measured. Used by `servotree sim servo-check` and its tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "servotree/sim_servo/live_scene.hpp"
#include "servotree/robot/pose.hpp"
#include "servotree/servo/demo.hpp"
#include "servotree/servo/demo_keyframe.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/keyframes.hpp"
#include "servotree/servo/observation.hpp"
#include "servotree/servo/sequence_tracker.hpp"
#include "servotree/servo/servo_controller.hpp"
#include "servotree/sim/rng.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/take_off.hpp"
#include "servotree/sim/world.hpp"
#include "servotree/util/seed_mix.hpp"

namespace servotree::sim_servo {

/// The frames a part servoes to, in order (SequenceTracker's plan).
std::vector<std::size_t> servoedKeyframes(const servo::Demonstration& demo, servo::OpticalFlow& flow,
                                                 const std::string& part = "grasp");

/// The first keyframe the grasp part servoes to.
std::size_t firstServoedKeyframe(const servo::Demonstration& demo, servo::OpticalFlow& flow,
                                        const std::string& part = "grasp");

/// Start displacement of one trial: TCP moved by (dx, dy) in the base plane and turned by dyaw
/// about the base z axis, each uniform in [-max, max].
struct TrialOffset {
  double dx_m = 0, dy_m = 0, dyaw_rad = 0;
};

/// Seeded, the same on every platform (sim::Rng).
inline TrialOffset trialOffset(std::uint64_t seed, int trial, double max_offset_m, double max_yaw_rad) {
  sim::Rng rng(util::spreadSeed(seed) + 7919u * static_cast<std::uint64_t>(trial) + 1);
  TrialOffset o;
  o.dx_m = rng.uniform(-max_offset_m, max_offset_m);
  o.dy_m = rng.uniform(-max_offset_m, max_offset_m);
  o.dyaw_rad = rng.uniform(-max_yaw_rad, max_yaw_rad);
  return o;
}

struct TrialParams {
  double threshold = servo::kTightKeyframeLoss;  ///< loss threshold of the keyframe (the tight one)
  servo::ServoParams servo;       ///< KeyframeServo parameters (step limit, relaxation, ...)
  int max_advances_per_move = 200;  ///< control periods allowed for one commanded goal
};

struct TrialResult {
  bool start_reached = false;     ///< the displaced start pose was reached
  std::string status;             ///< final servo status ("converged", "failed", ...) or the error
  std::string reason;             ///< why it failed
  bool converged = false;
  int steps = 0;                  ///< KeyframeServo steps (observations servoed on)
  int fit_failures = 0;           ///< of which had no usable fit
  int control_periods = 0;        ///< robot advance() calls while servoing
  double start_error_mm = 0, start_yaw_error_deg = 0;  ///< displacement actually reached
  double error_mm = NAN;          ///< final |p_tcp - p_demo|
  double yaw_error_deg = NAN;     ///< final yaw difference (signed)
  double rotation_error_deg = NAN;  ///< final full rotation distance
  double last_loss = NAN;         ///< loss of the last fitted correction
  double block_drift_mm = 0;      ///< how far the target block moved while servoing
  std::uint64_t live_seed = 0;    ///< scene seed of the live world
  BlockMove block_move;           ///< how the block was moved against the demo
};

inline double yawDifferenceDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return robot::wrapAngle(robot::yawOfGripperDown(a) - robot::yawOfGripperDown(b)) * 180.0 / M_PI;
}

/// The options of a trial's robot: its wrist camera renders at the demonstration's image size,
/// so live and demo frames are compared pixel for pixel.
sim::SimRobotOptions demoSizedRobot(const servo::Demonstration& demo);

/// One trial in a fresh live world (makeLiveScene: the demo's scene, or another seed with the
/// block moved). The TCP is commanded (never placed) to the displaced start, then servoed:
/// observe -> KeyframeServo::step -> command the goal -> advance until reached, until the servo
/// converges or gives up. Errors are measured against the keyframe's pose relative to the block
/// where it lies now (the demo's pose carried by the block's move).
TrialResult runServoTrial(const sim::SceneSpec& scene, const servo::Demonstration& demo, std::size_t frame,
                                 const std::string& object, const TrialOffset& offset, servo::OpticalFlow& flow,
                                 const TrialParams& params = {}, const LiveSceneSpec& live_spec = {},
                                 std::uint64_t seed = 0, int trial = 0);

/// Within the tolerance: converged, and 2 mm / 1 degree of the demo's TCP pose.
inline bool trialSucceeded(const TrialResult& r, double max_error_mm = 2.0, double max_yaw_deg = 1.0) {
  return r.converged && r.error_mm <= max_error_mm && std::abs(r.yaw_error_deg) <= max_yaw_deg;
}

}  // namespace servotree::sim_servo
