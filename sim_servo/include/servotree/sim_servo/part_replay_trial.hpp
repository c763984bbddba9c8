// The whole-part replay check in the simulation: from the scene's home pose, replay parts of a
// demonstration (grasp, then insert) through the tracker and its driver, the same loop a task
// node runs, in a live scene that differs from the demo's; then let the simulator judge the
// block. Every converged servo keyframe is compared with its true pose. Used by
// `servotree sim servo-check --parts` and its tests.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "servotree/sim_servo/live_scene.hpp"
#include "servotree/sim_servo/servo_trial.hpp"
#include "servotree/nodes/held_width.hpp"
#include "servotree/nodes/tracker_driver.hpp"
#include "servotree/sim/expert.hpp"

namespace servotree::sim_servo {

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
  bool tight() const { return threshold <= servo::kTightKeyframeLoss + 1e-9; }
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
  nodes::HeldWidth held;       ///< the widths at which the fingers hold something (as Grasp decides)
  std::optional<sim::FaultSpec> fault;
  /// The demo's target block pose per frame (sim::RecordedFrame::T_base_block), for the truth;
  /// may be empty.
  std::vector<Eigen::Isometry3d> demo_block_poses;
};

PartReplayResult runPartReplayTrial(const sim::SceneSpec& scene, const servo::Demonstration& demo,
                                           const std::vector<std::string>& parts, const std::string& object,
                                           servo::OpticalFlow& flow, const PartReplayParams& params,
                                           const LiveSceneSpec& live_spec, std::uint64_t seed, int trial);

/// Within the tolerance the issue sets for a converged keyframe: 2 mm and 1 degree.
inline bool withinTolerance(const KeyframeError& e, double max_mm = 2.0, double max_deg = 1.0) {
  return e.error_mm <= max_mm && std::abs(e.yaw_error_deg) <= max_deg;
}

}  // namespace servotree::sim_servo
