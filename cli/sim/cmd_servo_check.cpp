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
#include <sstream>

#include "args.hpp"
#include "command.hpp"
#include "recording_to_demo.hpp"
#include "servo_check.hpp"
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

int runServoCheck(const std::vector<std::string>& args) {
  std::string scene_name = "shape_sorting", object, trials_text = "50", seed_text = "0", flow_text = "dis",
              offset_text = "0.03", yaw_text = "15", threshold_text = "0.15", keyframe_text, json, resolution = "256x256";
  bool scene_per_trial = false;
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
  parser.option("--resolution", &resolution, "WxH", "wrist camera resolution (default 256x256)");
  parser.flag("--scene-per-trial", &scene_per_trial,
              "trial i uses scene seed N+i and its own demonstration (default: one demo, seed N)");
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
      return demos.emplace(scene_seed, sim_util::toDemonstration(rec, object + "_" + std::to_string(scene_seed)))
          .first->second;
    };

    sim_util::TrialParams params;
    params.threshold = threshold;
    std::cout << "servo check: " << scene.name << ", " << object << ", " << trials << " trials, seed " << seed
              << ", flow " << flow->spec().toString() << ", start offset up to " << max_offset_m * 100 << " cm and "
              << max_yaw_deg << " deg, threshold " << threshold << "\n";
    std::vector<sim_util::TrialResult> results;
    std::vector<double> steps_ok, steps_all, err_mm, yaw_deg;
    int ok = 0;
    std::ostringstream trials_json;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t t = 0; t < trials; ++t) {
      const std::uint64_t scene_seed = scene_per_trial ? seed + t : seed;
      const servo::Demonstration& demo = demoFor(scene_seed);
      std::size_t frame = 0;
      if (keyframe_text.empty()) {
        frame = sim_util::firstServoedKeyframe(demo, *flow);
      } else {
        const std::vector<std::size_t> keyframes = demo.keyframeIndices();
        if (keyframe >= keyframes.size())
          throw std::runtime_error("--keyframe " + keyframe_text + ": demo '" + demo.name + "' has " +
                                   std::to_string(keyframes.size()) + " keyframes");
        frame = keyframes[keyframe];
      }
      const sim_util::TrialOffset offset =
          sim_util::trialOffset(seed, static_cast<int>(t), max_offset_m, max_yaw_deg * M_PI / 180);
      const sim_util::TrialResult r = sim_util::runServoTrial(scene, demo, frame, object, offset, *flow, params);
      const bool success = sim_util::trialSucceeded(r);
      ok += success;
      steps_all.push_back(r.steps);
      if (success) steps_ok.push_back(r.steps);
      err_mm.push_back(r.error_mm);
      yaw_deg.push_back(std::abs(r.yaw_error_deg));
      std::cout << "trial " << std::setw(3) << t << " seed " << scene_seed << " frame " << frame << " start ("
                << std::fixed << std::setprecision(1) << std::showpos << offset.dx_m * 1000 << ", "
                << offset.dy_m * 1000 << ") mm " << offset.dyaw_rad * 180 / M_PI << " deg" << std::noshowpos
                << ": " << (success ? "ok  " : "FAIL") << " " << r.status << " after " << r.steps << " steps ("
                << r.fit_failures << " without fit), error " << std::setprecision(2) << r.error_mm << " mm "
                << std::showpos << r.yaw_error_deg << std::noshowpos << " deg"
                << (r.reason.empty() ? "" : " [" + r.reason + "]") << std::defaultfloat << "\n";
      trials_json << (t ? ",\n" : "") << "    {\"trial\": " << t << ", \"scene_seed\": " << scene_seed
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
          << ",\n  \"successes\": " << ok << ",\n  \"success_rate\": " << jsonNumber(rate / 100)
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
