// `servotree sim servo-check`: the closed-loop servo check in the simulation. Records
// an expert demonstration, then per seeded trial starts the TCP displaced from the demo's first
// servoed keyframe and servoes back through the Robot interface; reports the success rate within
// 2 mm / 1 degree, the median number of steps and the errors.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "args.hpp"
#include "command.hpp"
#include "recording_to_demo.hpp"
#include "servotree/checks/part_replay_trial.hpp"
#include "servotree/checks/servo_trial.hpp"
#include "servotree/sim/recorder.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool parseNumber(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

// --parts: replay the parts per trial and report grasps, insertions and every converged
// keyframe's true error, counting the converged ones that were not within 2 mm / 1 degree.
template <typename DemoFor, typename LiveFor>
int runPartsCheck(const sim::SceneSpec& scene, const std::string& object, const std::vector<std::string>& parts,
                  std::uint64_t trials, std::uint64_t seed, bool scene_per_trial, servo::OpticalFlow& flow,
                  checks::PartReplayParams params, const std::optional<sim::FaultSpec>& fault, DemoFor& demoFor,
                  LiveFor& liveFor, const std::vector<Eigen::Isometry3d>& demo_block_poses, const std::string& json) {
  std::string part_list;
  for (const std::string& p : parts) part_list += (part_list.empty() ? "" : ",") + p;
  std::cout << "part replay check: " << scene.name << ", " << object << ", parts " << part_list << ", " << trials
            << " trials, seed " << seed << ", flow " << flow.spec().toString() << "\n";
  std::map<std::string, int> verdicts;
  int grasped = 0, keyframes = 0, tight = 0, tight_outside = 0, loose_outside = 0;
  std::map<std::string, std::vector<double>> tight_err_mm, tight_yaw_deg;  // by anchor
  std::ostringstream rows;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t t = 0; t < trials; ++t) {
    const std::uint64_t scene_seed = scene_per_trial ? seed + t : seed;
    const servo::Demonstration& demo = demoFor(scene_seed);
    params.demo_block_poses = demo_block_poses;
    if (fault) {
      params.fault = *fault;
      params.fault->seed = fault->seed * 1000003u + t;
    }
    const checks::PartReplayResult r =
        checks::runPartReplayTrial(scene, demo, parts, object, flow, params, liveFor(t, scene_seed), seed, static_cast<int>(t));
    grasped += r.grasped;
    ++verdicts[r.verdict];
    std::ostringstream kf;
    for (const checks::KeyframeError& e : r.keyframes) {
      ++keyframes;
      const bool ok = checks::withinTolerance(e);
      if (e.tight()) {
        ++tight;
        tight_outside += !ok;
        tight_err_mm[e.place ? "place" : "object"].push_back(e.error_mm);
        tight_yaw_deg[e.place ? "place" : "object"].push_back(std::abs(e.yaw_error_deg));
      } else {
        loose_outside += !ok;
      }
      kf << " " << e.part[0] << e.frame << (e.place ? "p" : "o") << "=" << std::fixed << std::setprecision(1)
         << e.error_mm << "mm/" << std::setprecision(2) << e.yaw_error_deg << "deg" << (ok ? "" : "!")
         << std::defaultfloat;
    }
    std::cout << "trial " << std::setw(3) << t << " seed " << scene_seed << " live " << r.live_seed << " moved ("
              << std::fixed << std::setprecision(1) << std::showpos << r.block_move.dx_m * 1000 << ", "
              << r.block_move.dy_m * 1000 << ") mm " << r.block_move.dyaw_rad * 180 / M_PI << " deg" << std::noshowpos
              << std::defaultfloat << ": " << r.verdict << (r.grasped ? "" : " (not grasped)") << ", " << r.ticks
              << " ticks; keyframes" << kf.str() << (r.reason.empty() ? "" : " [" + r.failed_part + ": " + r.reason + "]")
              << "\n";
    rows << (t ? ",\n" : "") << "    {\"trial\": " << t << ", \"scene_seed\": " << scene_seed
         << ", \"live_seed\": " << r.live_seed << ", \"block_dx_m\": " << jsonNumber(r.block_move.dx_m)
         << ", \"block_dy_m\": " << jsonNumber(r.block_move.dy_m)
         << ", \"block_dyaw_deg\": " << jsonNumber(r.block_move.dyaw_rad * 180 / M_PI)
         << ", \"verdict\": " << jsonString(r.verdict) << ", \"grasped\": " << (r.grasped ? "true" : "false")
         << ", \"failed_part\": " << jsonString(r.failed_part) << ", \"reason\": " << jsonString(r.reason)
         << ", \"ticks\": " << r.ticks << ", \"keyframes\": [";
    for (std::size_t i = 0; i < r.keyframes.size(); ++i) {
      const checks::KeyframeError& e = r.keyframes[i];
      rows << (i ? ", " : "") << "{\"part\": " << jsonString(e.part) << ", \"frame\": " << e.frame
           << ", \"anchor\": \"" << (e.place ? "place" : "object") << "\", \"threshold\": " << jsonNumber(e.threshold)
           << ", \"threshold_used\": " << jsonNumber(e.threshold_used) << ", \"loss\": " << jsonNumber(e.loss)
           << ", \"error_mm\": " << jsonNumber(e.error_mm) << ", \"yaw_error_deg\": " << jsonNumber(e.yaw_error_deg)
           << "}";
    }
    rows << "]}";
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int inserted = verdicts["inserted"];
  std::cout << "grasped: " << grasped << "/" << trials << "\ninserted in the right hole: " << inserted << "/" << trials
            << "\nverdicts:";
  for (const auto& [verdict, n] : verdicts)
    if (n) std::cout << " " << verdict << " " << n;
  std::cout << "\nconverged keyframes: " << keyframes << ", of which tight " << tight << "; tight ones outside 2 mm / 1 deg: "
            << tight_outside << ", loose ones outside: " << loose_outside << "\n";
  for (const auto& [anchor, errors] : tight_err_mm) {
    const std::vector<double>& yaws = tight_yaw_deg[anchor];
    std::cout << std::fixed << std::setprecision(2) << "tight keyframes on the " << anchor << ": error median "
              << median(errors) << " mm, max " << *std::max_element(errors.begin(), errors.end()) << " mm; yaw median "
              << median(yaws) << " deg, max " << *std::max_element(yaws.begin(), yaws.end()) << " deg\n"
              << std::defaultfloat;
  }
  std::cout << std::fixed << std::setprecision(1) << "wall time " << wall_s << " s\n" << std::defaultfloat;
  if (!json.empty()) {
    std::ofstream out(json);
    out << "{\n  \"scene\": " << jsonString(scene.name) << ",\n  \"object\": " << jsonString(object)
        << ",\n  \"parts\": " << jsonString(part_list) << ",\n  \"seed\": " << seed << ",\n  \"trials\": " << trials
        << ",\n  \"grasped\": " << grasped << ",\n  \"inserted\": " << inserted
        << ",\n  \"converged_keyframes\": " << keyframes << ",\n  \"tight_keyframes\": " << tight
        << ",\n  \"tight_outside\": " << tight_outside << ",\n  \"loose_outside\": " << loose_outside
        << ",\n  \"results\": [\n" << rows.str() << "\n  ]\n}\n";
    if (!out) {
      std::cerr << "servotree sim servo-check: " << json << ": cannot write\n";
      return kFailure;
    }
  }
  return 100.0 * inserted >= 95.0 * static_cast<double>(trials) ? kSuccess : kFailure;
}

int runServoCheck(const std::vector<std::string>& args) {
  std::string scene_name = "shape_sorting", object, trials_text = "50", seed_text = "0", flow_text = "dis",
              offset_text = "0.03", yaw_text = "15", threshold_text = "0.15", keyframe_text, json, resolution = "256x256";
  std::string target_text, move_block_text, live_seed_text, parts_text, fault_text, erosion_text, flatten_text;
  bool scene_per_trial = false, consistency = false;
  ArgParser parser("servotree sim servo-check --object NAME [options]",
                   "Closed-loop servo check: records an expert demonstration of the block, then\n"
                   "per trial commands the TCP to the demo's first servoed keyframe displaced by a seeded\n"
                   "offset and servoes back (observe, KeyframeServo step, command the TCP, advance until\n"
                   "reached). A trial succeeds when the servo converged within 2 mm and 1 degree of the\n"
                   "keyframe's recorded TCP pose. Exit status 0 when at least 95 % succeed, 1 otherwise,\n"
                   "2 on invalid input.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene (default shape_sorting)");
  parser.option("--object", &object, "NAME", "block the demonstration picks (square, circle, triangle)");
  parser.option("--trials", &trials_text, "N", "number of trials (default 50)");
  parser.option("--seed", &seed_text, "N", "scene seed of the demonstration and seed of the offsets (default 0)");
  parser.option("--flow", &flow_text, "SPEC", "optical flow, e.g. dis:preset=fast (default dis, preset medium)");
  parser.option("--max-offset-m", &offset_text, "M", "largest |dx| and |dy| of the start (default 0.03)");
  parser.option("--max-yaw-deg", &yaw_text, "DEG", "largest |yaw| of the start (default 15)");
  parser.option("--threshold", &threshold_text, "LOSS", "keyframe loss threshold (default 0.15, the tight one: about 1.5 mm)");
  parser.option("--keyframe", &keyframe_text, "K",
                "servo to the demo's K-th keyframe (0 = frame 0) instead of the first servoed one");
  parser.option("--target", &target_text, "K",
                "servo to the grasp part's K-th servo target (0 = frame 0, 1 = above the block, 2 = before the close)");
  parser.option("--resolution", &resolution, "WxH", "wrist camera resolution (default 256x256)");
  parser.flag("--scene-per-trial", &scene_per_trial,
              "trial i uses scene seed N+i and its own demonstration (default: one demo, seed N)");
  parser.option("--move-block", &move_block_text, "M,DEG",
                "live scene: the block lies where the demo saw it, shifted by up to M metres and turned by up to "
                "DEG degrees (seeded per trial); errors are measured against the demo's pose relative to the block");
  parser.option("--live-seed", &live_seed_text, "S",
                "live scene seed of trial 0 (trial i: S+i) for the other blocks; default: the demo's own scene");
  parser.option("--parts", &parts_text, "P1,P2",
                "replay these parts of the demo from the home pose (e.g. grasp,insert) through the task layer's "
                "tracker instead of servoing one keyframe; the simulator judges the block");
  parser.option("--fault", &fault_text, "drop:p=P,...", "with --parts: open the fingers during the carry (seeded per trial)");
  parser.option("--mask-erosion", &erosion_text, "PX", "shrink the demo mask by PX pixels before matching (default: as shipped)");
  parser.option("--flatten", &flatten_text, "PX", "flatten the demo background beyond PX pixels of the mask (default: as shipped)");
  parser.flag("--consistency", &consistency, "forward-backward flow check (a second flow computation)");
  parser.option("--json", &json, "FILE", "also write every trial and the summary as JSON");
  if (auto exit_code = parser.parseOrExit(args, "servotree sim servo-check")) return *exit_code;
  std::uint64_t seed = 0, trials = 0, keyframe = 0;
  double max_offset_m = 0, max_yaw_deg = 0, threshold = 0;
  int width = 0, height = 0;
  if (object.empty()) {
    std::cerr << "servotree sim servo-check: --object is required\n";
    return kInvalidInput;
  }
  if (!sim_util::parseSeed(seed_text, seed) || !sim_util::parseSeed(trials_text, trials) || trials == 0 ||
      trials > 100000) {
    std::cerr << "servotree sim servo-check: --seed must be a non-negative integer and --trials a positive one\n";
    return kInvalidInput;
  }
  if (!parseNumber(offset_text, max_offset_m) || max_offset_m < 0 || max_offset_m > 0.2 ||
      !parseNumber(yaw_text, max_yaw_deg) || max_yaw_deg < 0 || max_yaw_deg > 90 ||
      !parseNumber(threshold_text, threshold) || threshold <= 0) {
    std::cerr << "servotree sim servo-check: --max-offset-m must be in [0, 0.2], --max-yaw-deg in [0, 90] and "
                 "--threshold > 0\n";
    return kInvalidInput;
  }
  if (!keyframe_text.empty() && !sim_util::parseSeed(keyframe_text, keyframe)) {
    std::cerr << "servotree sim servo-check: --keyframe '" << keyframe_text << "' is not a non-negative integer\n";
    return kInvalidInput;
  }
  if (!sim_util::parseResolution(resolution, width, height)) {
    std::cerr << "servotree sim servo-check: --resolution '" << resolution << "' is not WxH with 16..4096 pixels\n";
    return kInvalidInput;
  }
  checks::LiveSceneSpec live_spec;
  if (!move_block_text.empty()) {
    const std::size_t comma = move_block_text.find(',');
    double turn_deg = 0;
    if (comma == std::string::npos || !parseNumber(move_block_text.substr(0, comma), live_spec.max_shift_m) ||
        !parseNumber(move_block_text.substr(comma + 1), turn_deg) || live_spec.max_shift_m < 0 ||
        live_spec.max_shift_m > 0.1 || turn_deg < 0 || turn_deg > 90) {
      std::cerr << "servotree sim servo-check: --move-block '" << move_block_text
                << "' is not M,DEG with M in [0, 0.1] metres and DEG in [0, 90] degrees\n";
      return kInvalidInput;
    }
    live_spec.max_turn_rad = turn_deg * M_PI / 180;
  }
  std::uint64_t live_seed = 0;
  if (!live_seed_text.empty() && !sim_util::parseSeed(live_seed_text, live_seed)) {
    std::cerr << "servotree sim servo-check: --live-seed '" << live_seed_text << "' is not a non-negative integer\n";
    return kInvalidInput;
  }
  std::vector<std::string> parts;
  for (std::size_t start = 0; !parts_text.empty() && start <= parts_text.size();) {
    const std::size_t comma = std::min(parts_text.find(',', start), parts_text.size());
    parts.push_back(parts_text.substr(start, comma - start));
    if (parts.back().empty()) {
      std::cerr << "servotree sim servo-check: --parts '" << parts_text << "' has an empty part name\n";
      return kInvalidInput;
    }
    start = comma + 1;
  }
  std::optional<sim::FaultSpec> fault;
  if (!fault_text.empty()) {
    if (parts.empty()) {
      std::cerr << "servotree sim servo-check: --fault needs --parts (a drop happens while carrying)\n";
      return kInvalidInput;
    }
    try {
      fault = sim::parseFaultSpec(fault_text);
    } catch (const std::exception& e) {
      std::cerr << "servotree sim servo-check: --fault: " << e.what() << "\n";
      return kInvalidInput;
    }
  }
  servo::MatchParams match = servo::ServoParams().match;
  std::uint64_t erosion = 0, flatten = 0;
  if ((!erosion_text.empty() && (!sim_util::parseSeed(erosion_text, erosion) || erosion > 20)) ||
      (!flatten_text.empty() && (!sim_util::parseSeed(flatten_text, flatten) || flatten > 100))) {
    std::cerr << "servotree sim servo-check: --mask-erosion takes 0..20 and --flatten 0..100 pixels\n";
    return kInvalidInput;
  }
  if (!erosion_text.empty()) match.correspondences.mask_erosion_px = static_cast<int>(erosion);
  if (!flatten_text.empty()) match.flatten_background_px = static_cast<int>(flatten);
  match.check_consistency = match.check_consistency || consistency;
  std::unique_ptr<servo::OpticalFlow> flow;
  try {
    flow = servo::makeOpticalFlow(flow_text);
  } catch (const std::exception& e) {
    std::cerr << "servotree sim servo-check: --flow: " << e.what() << "\n";
    return kInvalidInput;
  }
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(scene_name));
    scene.blockIndex(object);
    std::map<std::uint64_t, servo::Demonstration> demos;
    std::vector<Eigen::Isometry3d> demo_block_poses;  // truth of the demo in memory, for judging
    auto demoFor = [&](std::uint64_t scene_seed) -> const servo::Demonstration& {
      auto it = demos.find(scene_seed);
      if (it != demos.end()) return it->second;
      sim::RecordOptions options;
      options.width_px = width;
      options.height_px = height;
      const sim::Recording rec = sim::recordExpertEpisode(scene, scene_seed, object, options);
      if (!rec.result.success)
        throw std::runtime_error("the expert failed on seed " + std::to_string(scene_seed) + ": " + rec.result.failure);
      demos.clear();  // one demonstration in memory at a time (each is ~100 MB of images)
      demo_block_poses.clear();
      for (const sim::RecordedFrame& f : rec.frames) demo_block_poses.push_back(f.T_base_block);
      return demos.emplace(scene_seed, sim_util::toDemonstration(rec, object + "_" + std::to_string(scene_seed)))
          .first->second;
    };

    const auto liveFor = [&](std::uint64_t t, std::uint64_t scene_seed) {
      checks::LiveSceneSpec spec = live_spec;
      if (!live_seed_text.empty())
        spec.seed_offset = static_cast<std::int64_t>(live_seed + t) - static_cast<std::int64_t>(scene_seed);
      return spec;
    };
    if (!parts.empty()) {
      checks::PartReplayParams replay;
      replay.sequence.servo.match = match;
      return runPartsCheck(scene, object, parts, trials, seed, scene_per_trial, *flow, replay, fault, demoFor, liveFor,
                           demo_block_poses, json);
    }
    checks::TrialParams params;
    params.threshold = threshold;
    params.servo.match = match;
    // As in a replay (SequenceParams::no_relaxation_at_or_below): a tight threshold is kept.
    if (threshold <= servo::SequenceParams().no_relaxation_at_or_below) params.servo.max_threshold = threshold;
    std::cout << "servo check: " << scene.name << ", " << object << ", " << trials << " trials, seed " << seed
              << ", flow " << flow->spec().toString() << ", start offset up to " << max_offset_m * 100 << " cm and "
              << max_yaw_deg << " deg, threshold " << threshold << "\n";
    std::vector<checks::TrialResult> results;
    std::vector<double> steps_ok, steps_all, err_mm, yaw_deg;
    int ok = 0, converged_outside = 0;
    std::ostringstream trials_json;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t t = 0; t < trials; ++t) {
      const std::uint64_t scene_seed = scene_per_trial ? seed + t : seed;
      const servo::Demonstration& demo = demoFor(scene_seed);
      std::size_t frame = 0;
      if (!target_text.empty()) {
        std::uint64_t k = 0;
        const std::vector<std::size_t> targets = checks::servoedKeyframes(demo, *flow);
        if (!sim_util::parseSeed(target_text, k) || k >= targets.size())
          throw std::runtime_error("--target " + target_text + ": demo '" + demo.name + "' has " +
                                   std::to_string(targets.size()) + " servo targets in its grasp part");
        frame = targets[k];
      } else if (keyframe_text.empty()) {
        frame = checks::firstServoedKeyframe(demo, *flow);
      } else {
        const std::vector<std::size_t> keyframes = demo.keyframeIndices();
        if (keyframe >= keyframes.size())
          throw std::runtime_error("--keyframe " + keyframe_text + ": demo '" + demo.name + "' has " +
                                   std::to_string(keyframes.size()) + " keyframes");
        frame = keyframes[keyframe];
      }
      const checks::TrialOffset offset =
          checks::trialOffset(seed, static_cast<int>(t), max_offset_m, max_yaw_deg * M_PI / 180);
      const checks::TrialResult r = checks::runServoTrial(scene, demo, frame, object, offset, *flow, params,
                                                              liveFor(t, scene_seed), seed, static_cast<int>(t));
      const bool success = checks::trialSucceeded(r);
      ok += success;
      converged_outside += r.converged && !success;
      steps_all.push_back(r.steps);
      if (success) steps_ok.push_back(r.steps);
      err_mm.push_back(r.error_mm);
      yaw_deg.push_back(std::abs(r.yaw_error_deg));
      std::cout << "trial " << std::setw(3) << t << " seed " << scene_seed << " live " << r.live_seed;
      if (live_spec.movesBlock())
        std::cout << " block moved (" << std::fixed << std::setprecision(1) << std::showpos << r.block_move.dx_m * 1000
                  << ", " << r.block_move.dy_m * 1000 << ") mm " << r.block_move.dyaw_rad * 180 / M_PI << " deg"
                  << std::noshowpos << std::defaultfloat;
      std::cout << " frame " << frame << " start ("
                << std::fixed << std::setprecision(1) << std::showpos << offset.dx_m * 1000 << ", "
                << offset.dy_m * 1000 << ") mm " << offset.dyaw_rad * 180 / M_PI << " deg" << std::noshowpos
                << ": " << (success ? "ok  " : "FAIL") << " " << r.status << " after " << r.steps << " steps ("
                << r.fit_failures << " without fit), error " << std::setprecision(2) << r.error_mm << " mm "
                << std::showpos << r.yaw_error_deg << std::noshowpos << " deg"
                << (r.reason.empty() ? "" : " [" + r.reason + "]") << std::defaultfloat << "\n";
      trials_json << (t ? ",\n" : "") << "    {\"trial\": " << t << ", \"scene_seed\": " << scene_seed
                  << ", \"live_seed\": " << r.live_seed << ", \"block_dx_m\": " << jsonNumber(r.block_move.dx_m)
                  << ", \"block_dy_m\": " << jsonNumber(r.block_move.dy_m)
                  << ", \"block_dyaw_deg\": " << jsonNumber(r.block_move.dyaw_rad * 180 / M_PI)
                  << ", \"frame\": " << frame << ", \"dx_m\": " << jsonNumber(offset.dx_m)
                  << ", \"dy_m\": " << jsonNumber(offset.dy_m) << ", \"dyaw_deg\": "
                  << jsonNumber(offset.dyaw_rad * 180 / M_PI) << ", \"success\": " << (success ? "true" : "false")
                  << ", \"status\": " << jsonString(r.status) << ", \"reason\": " << jsonString(r.reason)
                  << ", \"steps\": " << r.steps << ", \"fit_failures\": " << r.fit_failures
                  << ", \"control_periods\": " << r.control_periods << ", \"error_mm\": " << jsonNumber(r.error_mm)
                  << ", \"yaw_error_deg\": " << jsonNumber(r.yaw_error_deg)
                  << ", \"rotation_error_deg\": " << jsonNumber(r.rotation_error_deg)
                  << ", \"last_loss\": " << jsonNumber(r.last_loss)
                  << ", \"block_drift_mm\": " << jsonNumber(r.block_drift_mm) << "}";
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = 100.0 * ok / static_cast<double>(trials);
    const double max_err = *std::max_element(err_mm.begin(), err_mm.end());
    const double max_yaw = *std::max_element(yaw_deg.begin(), yaw_deg.end());
    std::cout << std::fixed << std::setprecision(1) << "success within 2 mm / 1 deg: " << ok << "/" << trials << " ("
              << rate << " %)\n"
              << "reported converged while outside 2 mm / 1 deg: " << converged_outside << "/" << trials << "\n"
              << "median steps: " << median(steps_ok) << " (successful trials), " << median(steps_all)
              << " (all)\n"
              << std::setprecision(2) << "final position error: median " << median(err_mm) << " mm, max " << max_err
              << " mm\n"
              << "final yaw error: median " << median(yaw_deg) << " deg, max " << max_yaw << " deg\n"
              << std::setprecision(1) << "wall time " << wall_s << " s\n";
    if (!json.empty()) {
      std::ofstream out(json);
      out << "{\n  \"scene\": " << jsonString(scene.name) << ",\n  \"object\": " << jsonString(object)
          << ",\n  \"seed\": " << seed << ",\n  \"scene_per_trial\": " << (scene_per_trial ? "true" : "false")
          << ",\n  \"flow\": " << jsonString(flow->spec().toString()) << ",\n  \"max_offset_m\": "
          << jsonNumber(max_offset_m) << ",\n  \"max_yaw_deg\": " << jsonNumber(max_yaw_deg)
          << ",\n  \"threshold\": " << jsonNumber(threshold) << ",\n  \"trials\": " << trials
          << ",\n  \"successes\": " << ok << ",\n  \"converged_outside\": " << converged_outside << ",\n  \"success_rate\": " << jsonNumber(rate / 100)
          << ",\n  \"median_steps_successful\": " << jsonNumber(median(steps_ok))
          << ",\n  \"median_steps\": " << jsonNumber(median(steps_all))
          << ",\n  \"median_error_mm\": " << jsonNumber(median(err_mm)) << ",\n  \"max_error_mm\": "
          << jsonNumber(max_err) << ",\n  \"median_yaw_error_deg\": " << jsonNumber(median(yaw_deg))
          << ",\n  \"max_yaw_error_deg\": " << jsonNumber(max_yaw) << ",\n  \"results\": [\n"
          << trials_json.str() << "\n  ]\n}\n";
      if (!out) {
        std::cerr << "servotree sim servo-check: " << json << ": cannot write\n";
        return kFailure;
      }
    }
    return rate >= 95.0 ? kSuccess : kFailure;
  } catch (const sim::SceneError& e) {
    std::cerr << "servotree sim servo-check: " << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "servotree sim servo-check: " << e.what() << "\n";
    return kFailure;
  }
}

const bool registered = registerCommand(
    {"sim servo-check", "closed-loop servo check: success rate within 2 mm / 1 deg",
     &runServoCheck});

}  // namespace
}  // namespace servotree::cli
