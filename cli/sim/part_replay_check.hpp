// The whole-part replay check in the simulation: from the scene's home pose, replay parts of a
// demonstration (grasp, then insert) through the tracker and its driver, the same loop a task
// node runs, in a live scene that differs from the demo's; then let the simulator judge the
// block. Every converged servo keyframe is compared with its true pose. Header-only so
// `servotree sim servo-check --parts` and its test share it.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "live_scene.hpp"
#include "servo_check.hpp"
#include "servotree/nodes/tracker_driver.hpp"
#include "servotree/sim/expert.hpp"

namespace servotree::cli::sim_util {

/// One converged servo keyframe against the truth: for a frame anchored on the object, the TCP
/// pose that puts the block, where it lies at that moment, where it was against the TCP in the
/// demo's frame (both block poses from the simulator; without the demo's, its first pose carried
/// by the block's move); for one anchored on the place (the fixed box), the demo's pose itself.
struct KeyframeError {
  std::string part;
  std::size_t frame = 0;
  bool place = false;           ///< anchored on the place, not the object
  double threshold = 0;         ///< the keyframe's own threshold
  double threshold_used = 0;    ///< in force when it converged
  double loss = NAN;
  double error_mm = NAN, yaw_error_deg = NAN;
  bool tight() const { return threshold <= 0.15 + 1e-9; }
};

struct PartReplayResult {
  std::uint64_t live_seed = 0;
  BlockMove block_move;
  std::string failed_part;    ///< empty when every part ended Done
  std::string reason;         ///< why it failed
  bool grasped = false;       ///< after the grasp part, the fingers hold something (measured width)
  bool dropped = false;       ///< the measured width said the block was lost while carrying
  std::string verdict;        ///< inserted, wrong_hole, dropped, not_grasped, on_table
  int ticks = 0;              ///< control periods
  double sim_time_s = 0;
  std::vector<KeyframeError> keyframes;
};

struct PartReplayParams {
  servo::SequenceParams sequence;
  int max_ticks_per_part = 1500;
  double held_min_m = 0.004;   ///< a closed gripper wider than this holds something
  double held_max_m = 0.075;   ///< and narrower than this (forced open reads ~0.08)
  std::optional<sim::FaultSpec> fault;
  /// The demo's target block pose per frame (sim::RecordedFrame::T_base_block), for the truth;
  /// may be empty.
  std::vector<Eigen::Isometry3d> demo_block_poses;
};

inline bool holding(double gripper_width_m, const PartReplayParams& p) {
  return gripper_width_m > p.held_min_m && gripper_width_m < p.held_max_m;
}

inline PartReplayResult runPartReplayTrial(const sim::SceneSpec& scene, const servo::Demonstration& demo,
                                           const std::vector<std::string>& parts, const std::string& object,
                                           servo::OpticalFlow& flow, const PartReplayParams& params,
                                           const LiveSceneSpec& live_spec, std::uint64_t seed, int trial) {
  PartReplayResult r;
  const int block = scene.blockIndex(object);
  LiveScene live = makeLiveScene(scene, demo.scene_seed, block, live_spec, seed, trial);
  r.live_seed = live.seed;
  r.block_move = live.move;
  sim::World& world = *live.world;
  if (params.fault) world.setFault(*params.fault);
  sim::SimRobotOptions options;
  options.image_width_px = demo.intrinsics.width;
  options.image_height_px = demo.intrinsics.height;
  sim::SimRobot robot(world, options);

  bool carrying = false;
  for (const std::string& part : parts) {
    servo::SequenceTracker tracker(demo, part, flow, params.sequence);
    nodes::TrackerDriver driver(robot, tracker);
    nodes::DriverTick tick;
    std::vector<Eigen::Isometry3d> block_at_convergence;
    for (int i = 0; i < params.max_ticks_per_part; ++i) {
      const std::size_t converged_before = tracker.converged().size();
      const Eigen::Isometry3d T_block_before = world.blockPose(block);
      tick = driver.tick();
      ++r.ticks;
      // The convergence was decided on the observation taken before this tick's period.
      if (tracker.converged().size() > converged_before) block_at_convergence.push_back(T_block_before);
      if (tick.done() || tick.failed()) break;
      // A carried block that leaves the fingers shows in the width, as on a real gripper. The
      // width is what the robot's observation reports; read here without rendering a frame.
      if (carrying && tick.action.kind != servo::TrackerActionKind::SetGripper && world.gripperClosedCommand() &&
          !holding(world.gripperWidth(), params)) {
        driver.halt();
        r.dropped = true;
        tick.error = "the block was lost while carrying (gripper width " +
                     std::to_string(world.gripperWidth() * 1000.0) + " mm)";
        break;
      }
    }
    for (std::size_t k = 0; k < tracker.converged().size(); ++k) {
      const servo::ConvergedServo& c = tracker.converged()[k];
      KeyframeError e;
      e.part = part;
      e.frame = c.frame;
      e.place = demo.frames[c.frame].mask_anchor == servo::MaskAnchor::Place;
      e.threshold = c.base_threshold;
      e.threshold_used = c.step.threshold;
      e.loss = c.step.loss.value_or(NAN);
      const Eigen::Isometry3d& T_demo_tcp = demo.frames[c.frame].T_base_tcp;
      Eigen::Isometry3d truth = e.place ? T_demo_tcp : live.motion * T_demo_tcp;
      if (!e.place && c.frame < params.demo_block_poses.size() && k < block_at_convergence.size())
        truth = block_at_convergence[k] * params.demo_block_poses[c.frame].inverse() * T_demo_tcp;
      e.error_mm = 1000.0 * (c.T_base_tcp.translation() - truth.translation()).norm();
      e.yaw_error_deg = yawDifferenceDeg(c.T_base_tcp, truth);
      r.keyframes.push_back(e);
    }
    if (!tick.done()) {
      r.failed_part = part;
      r.reason = tick.error.empty() ? "tick limit of " + std::to_string(params.max_ticks_per_part) + " reached" : tick.error;
      break;
    }
    if (part == "grasp") {
      r.grasped = holding(world.gripperWidth(), params);
      carrying = r.grasped;
      if (!r.grasped) {
        r.failed_part = part;
        r.reason = "nothing held after the grasp (gripper width " + std::to_string(world.gripperWidth() * 1000.0) + " mm)";
        break;
      }
    }
    if (part == "insert") carrying = false;
  }
  world.stepFor(1.5);  // let the block settle before judging
  r.sim_time_s = world.time();
  const sim::BlockStatus s = world.blockStatus(block);
  if (s.inserted) r.verdict = "inserted";
  else if (s.inside_box) r.verdict = "wrong_hole";
  else if (r.dropped) r.verdict = "dropped";
  else if (!r.grasped) r.verdict = "not_grasped";
  else r.verdict = "on_table";
  return r;
}

/// Within the tolerance the issue sets for a converged keyframe: 2 mm and 1 degree.
inline bool withinTolerance(const KeyframeError& e, double max_mm = 2.0, double max_deg = 1.0) {
  return e.error_mm <= max_mm && std::abs(e.yaw_error_deg) <= max_deg;
}

}  // namespace servotree::cli::sim_util
