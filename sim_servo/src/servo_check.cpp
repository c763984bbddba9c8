#include "servotree/sim_servo/servo_check.hpp"

#include <algorithm>
#include <chrono>

#include "servotree/servo/sequence_tracker.hpp"
#include "servotree/sim/block_verdict.hpp"
#include "servotree/sim/recorder.hpp"
#include "servotree/sim_servo/recording_to_demo.hpp"

namespace servotree::sim_servo {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double largest(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The expert's demonstration of the block for one scene seed, recorded when first asked for;
// one in memory at a time (each is ~100 MB of images), with the block's true pose per frame.
class DemoSource {
 public:
  DemoSource(const sim::SceneSpec& scene, const ServoCheckOptions& options) : scene_(scene), options_(options) {}

  const servo::Demonstration& demoFor(std::uint64_t scene_seed) {
    if (demo_ && seed_ == scene_seed) return *demo_;
    sim::RecordOptions record;
    record.width_px = options_.width_px;
    record.height_px = options_.height_px;
    const sim::Recording rec = sim::recordExpertEpisode(scene_, scene_seed, options_.object, record);
    if (!rec.result.success)
      throw std::runtime_error("the expert failed on seed " + std::to_string(scene_seed) + ": " + rec.result.failure);
    demo_.reset();
    block_poses_.clear();
    for (const sim::RecordedFrame& f : rec.frames) block_poses_.push_back(f.T_base_block);
    demo_ = toDemonstration(rec, options_.object + "_" + std::to_string(scene_seed));
    seed_ = scene_seed;
    return *demo_;
  }
  /// The demonstration's target block pose per frame (the truth, for judging).
  const std::vector<Eigen::Isometry3d>& blockPoses() const { return block_poses_; }

 private:
  const sim::SceneSpec& scene_;
  const ServoCheckOptions& options_;
  std::optional<servo::Demonstration> demo_;
  std::uint64_t seed_ = 0;
  std::vector<Eigen::Isometry3d> block_poses_;
};

LiveSceneSpec liveFor(const ServoCheckOptions& options, std::uint64_t trial, std::uint64_t scene_seed) {
  LiveSceneSpec spec = options.live;
  if (options.live_seed)
    spec.seed_offset = static_cast<std::int64_t>(*options.live_seed + trial) - static_cast<std::int64_t>(scene_seed);
  return spec;
}

std::size_t frameFor(const servo::Demonstration& demo, servo::OpticalFlow& flow, const ServoCheckOptions& options) {
  if (options.target) {
    const std::vector<std::size_t> targets = servoedKeyframes(demo, flow);
    if (*options.target >= targets.size())
      throw FrameChoiceError("demo '" + demo.name + "' has " + std::to_string(targets.size()) +
                             " servo targets in its grasp part");
    return targets[*options.target];
  }
  if (!options.keyframe) return firstServoedKeyframe(demo, flow);
  const std::vector<std::size_t> keyframes = demo.keyframeIndices();
  if (*options.keyframe >= keyframes.size())
    throw FrameChoiceError("demo '" + demo.name + "' has " + std::to_string(keyframes.size()) + " keyframes");
  return keyframes[*options.keyframe];
}

// A report of `options` on `scene` with no trial yet.
template <typename Report>
Report emptyReport(const sim::SceneSpec& scene, const servo::OpticalFlow& flow, const ServoCheckOptions& options) {
  Report report;
  report.scene = scene.name;
  report.flow = flow.spec().toString();
  report.options = options;
  return report;
}

// A trial's number and scene seed, filled in.
template <typename Trial>
Trial numberedTrial(const ServoCheckOptions& options, std::uint64_t t) {
  Trial trial;
  trial.trial = t;
  trial.scene_seed = options.scene_per_trial ? options.seed + t : options.seed;
  return trial;
}

}  // namespace

ServoCheckReport runServoCheck(const sim::SceneSpec& scene, servo::OpticalFlow& flow, const ServoCheckOptions& options,
                               const std::function<void(const ServoCheckTrial&)>& on_trial) {
  auto report = emptyReport<ServoCheckReport>(scene, flow, options);
  TrialParams params;
  params.threshold = options.threshold;
  params.servo.match = options.match;
  // As in a replay (SequenceParams::no_relaxation_at_or_below): a tight threshold is kept.
  if (options.threshold <= servo::SequenceParams().no_relaxation_at_or_below) params.servo.max_threshold = options.threshold;
  DemoSource demos(scene, options);
  std::vector<double> steps_ok, steps_all, err_mm, yaw_deg;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t t = 0; t < options.trials; ++t) {
    auto trial = numberedTrial<ServoCheckTrial>(options, t);
    const servo::Demonstration& demo = demos.demoFor(trial.scene_seed);
    trial.frame = frameFor(demo, flow, options);
    trial.offset = trialOffset(options.seed, static_cast<int>(t), options.max_offset_m, options.max_yaw_deg * M_PI / 180);
    trial.result = runServoTrial(scene, demo, trial.frame, options.object, trial.offset, flow, params,
                                 liveFor(options, t, trial.scene_seed), options.seed, static_cast<int>(t));
    const TrialResult& r = trial.result;
    trial.success = trialSucceeded(r);
    report.successes += trial.success;
    report.converged_outside += r.converged && !trial.success;
    steps_all.push_back(r.steps);
    if (trial.success) steps_ok.push_back(r.steps);
    err_mm.push_back(r.error_mm);
    yaw_deg.push_back(std::abs(r.yaw_error_deg));
    report.trials.push_back(trial);
    if (on_trial) on_trial(report.trials.back());
  }
  report.wall_s = seconds(t0);
  report.median_steps_successful = median(steps_ok);
  report.median_steps = median(steps_all);
  report.median_error_mm = median(err_mm);
  report.max_error_mm = largest(err_mm);
  report.median_yaw_error_deg = median(yaw_deg);
  report.max_yaw_error_deg = largest(yaw_deg);
  return report;
}

PartCheckReport runPartCheck(const sim::SceneSpec& scene, servo::OpticalFlow& flow, const ServoCheckOptions& options,
                             const std::function<void(const PartCheckTrial&)>& on_trial) {
  auto report = emptyReport<PartCheckReport>(scene, flow, options);
  PartReplayParams params;
  params.sequence.servo.match = options.match;
  DemoSource demos(scene, options);
  std::map<std::string, std::vector<double>> tight_err_mm, tight_yaw_deg;  // by anchor
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t t = 0; t < options.trials; ++t) {
    auto trial = numberedTrial<PartCheckTrial>(options, t);
    const servo::Demonstration& demo = demos.demoFor(trial.scene_seed);
    params.demo_block_poses = demos.blockPoses();
    if (options.fault) {
      params.fault = *options.fault;
      params.fault->seed = options.fault->seed * 1000003u + t;
    }
    trial.result = runPartReplayTrial(scene, demo, options.parts, options.object, flow, params,
                                      liveFor(options, t, trial.scene_seed), options.seed, static_cast<int>(t));
    const PartReplayResult& r = trial.result;
    report.grasped += r.grasped;
    ++report.verdicts[r.verdict];
    for (const KeyframeError& e : r.keyframes) {
      ++report.keyframes;
      const bool ok = withinTolerance(e);
      if (e.tight()) {
        ++report.tight;
        report.tight_outside += !ok;
        tight_err_mm[e.place ? "place" : "object"].push_back(e.error_mm);
        tight_yaw_deg[e.place ? "place" : "object"].push_back(std::abs(e.yaw_error_deg));
      } else {
        report.loose_outside += !ok;
      }
    }
    report.trials.push_back(std::move(trial));
    if (on_trial) on_trial(report.trials.back());
  }
  report.wall_s = seconds(t0);
  const auto inserted = report.verdicts.find(sim::toString(sim::BlockVerdict::kInserted));
  report.inserted = inserted == report.verdicts.end() ? 0 : inserted->second;
  for (const auto& [anchor, errors] : tight_err_mm) {
    const std::vector<double>& yaws = tight_yaw_deg[anchor];
    report.tight_errors.push_back({anchor, median(errors), largest(errors), median(yaws), largest(yaws)});
  }
  return report;
}

}  // namespace servotree::sim_servo
