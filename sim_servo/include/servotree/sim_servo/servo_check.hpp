// `servotree sim servo-check` as library code: records an expert demonstration of a block (one,
// or with scene_per_trial one per trial), then runs seeded trials in live scenes and collects
// their results and the summary (success counts, medians) as values.
//   The servo check: per trial the TCP starts displaced from one keyframe of the demo (by
//     default the first one the grasp part servoes to) and servoes back (runServoTrial); a trial
//     succeeds when it converged within 2 mm / 1 degree of the keyframe's pose.
//   The part replay check: per trial whole parts of the demo are replayed from the home pose
//     (runPartReplayTrial) and the simulator judges the block.
// servo_check_report.hpp turns the results into the command's lines and its JSON report.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "servotree/servo/flow.hpp"
#include "servotree/servo/keyframes.hpp"
#include "servotree/servo/servo_controller.hpp"
#include "servotree/sim/scene.hpp"
#include "servotree/sim/world.hpp"
#include "servotree/sim_servo/live_scene.hpp"
#include "servotree/sim_servo/part_replay_trial.hpp"
#include "servotree/sim_servo/servo_trial.hpp"

namespace servotree::sim_servo {

struct ServoCheckOptions {
  std::string object;                 ///< the block the demonstration picks
  std::uint64_t trials = 50;
  std::uint64_t seed = 0;             ///< scene seed of the demonstration and seed of the offsets
  bool scene_per_trial = false;       ///< trial i uses scene seed seed + i and its own demonstration
  int width_px = 256, height_px = 256;  ///< the demonstration's (and so the wrist camera's) image size
  LiveSceneSpec live;                 ///< how the block is moved in the live scene
  std::optional<std::uint64_t> live_seed;  ///< live scene seed of trial 0 (trial i: S + i); none: the demo's
  servo::MatchParams match = servo::ServoParams().match;
  // The servo check.
  double max_offset_m = 0.03;         ///< largest |dx| and |dy| of the start
  double max_yaw_deg = 15;            ///< largest |yaw| of the start
  double threshold = servo::kTightKeyframeLoss;  ///< the keyframe's loss threshold
  std::optional<std::uint64_t> keyframe;  ///< servo to the demo's K-th keyframe (0 = frame 0)
  std::optional<std::uint64_t> target;    ///< servo to the grasp part's K-th servo target (wins over keyframe)
  // The part replay check.
  std::vector<std::string> parts;     ///< the parts replayed, in order (grasp, insert)
  std::optional<sim::FaultSpec> fault;  ///< a drop during the carry, seeded per trial
};

/// The demonstration has no keyframe or servo target `options.keyframe` / `options.target`;
/// what() says how many it has ("demo 'square_0' has 3 servo targets in its grasp part").
class FrameChoiceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ServoCheckTrial {
  std::uint64_t trial = 0, scene_seed = 0;
  std::size_t frame = 0;  ///< the keyframe servoed to
  TrialOffset offset;
  TrialResult result;
  bool success = false;   ///< trialSucceeded()
};

struct ServoCheckReport {
  std::string scene, flow;  ///< the scene's name and the flow's spec
  ServoCheckOptions options;
  std::vector<ServoCheckTrial> trials;
  int successes = 0;
  int converged_outside = 0;  ///< reported converged while outside 2 mm / 1 degree
  double median_steps_successful = NAN, median_steps = NAN;
  double median_error_mm = NAN, max_error_mm = NAN, median_yaw_error_deg = NAN, max_yaw_error_deg = NAN;
  double wall_s = 0;          ///< recording the demonstrations included

  double successPercent() const { return 100.0 * successes / static_cast<double>(trials.size()); }
  /// At least 95 % of the trials succeeded.
  bool passed() const { return successPercent() >= 95.0; }
};

struct PartCheckTrial {
  std::uint64_t trial = 0, scene_seed = 0;
  PartReplayResult result;
};

/// The tight keyframes' true errors on one anchor ("object" or "place").
struct TightKeyframeErrors {
  std::string anchor;
  double median_mm = NAN, max_mm = NAN, median_yaw_deg = NAN, max_yaw_deg = NAN;  ///< yaw: |error|
};

struct PartCheckReport {
  std::string scene, flow;
  ServoCheckOptions options;
  std::vector<PartCheckTrial> trials;
  int grasped = 0, inserted = 0;    ///< inserted: through the block's own hole
  std::map<std::string, int> verdicts;  ///< sim::toString(BlockVerdict) -> trials
  int keyframes = 0;                ///< converged keyframes
  int tight = 0;                    ///< of which tight (KeyframeError::tight)
  int tight_outside = 0, loose_outside = 0;  ///< not withinTolerance()
  std::vector<TightKeyframeErrors> tight_errors;  ///< per anchor that had tight keyframes, by name
  double wall_s = 0;

  /// The block went in through its own hole in at least 95 % of the trials.
  bool passed() const { return 100.0 * inserted >= 95.0 * static_cast<double>(trials.size()); }
};

/// The servo check over `options.trials` trials; `on_trial`, when given, sees each trial as it
/// ends. Throws sim::SceneError for an unknown block, FrameChoiceError, and std::runtime_error
/// when the expert fails to record a demonstration.
ServoCheckReport runServoCheck(const sim::SceneSpec& scene, servo::OpticalFlow& flow, const ServoCheckOptions& options,
                               const std::function<void(const ServoCheckTrial&)>& on_trial = {});

/// The part replay check of `options.parts` over `options.trials` trials; `on_trial` as above.
PartCheckReport runPartCheck(const sim::SceneSpec& scene, servo::OpticalFlow& flow, const ServoCheckOptions& options,
                             const std::function<void(const PartCheckTrial&)>& on_trial = {});

}  // namespace servotree::sim_servo
