// `servotree sim servo-check`: the closed-loop servo check in the simulation (docs/servo.md).
// The checks are sim_servo::runServoCheck and runPartCheck (servo_check.hpp); this file reads
// the options, prints what the checks return and writes their JSON.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "args.hpp"
#include "command.hpp"
#include "servotree/sim_servo/servo_check.hpp"
#include "servotree/sim_servo/servo_check_report.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

const std::string kCommand = "servotree sim servo-check";

// Prints the report and writes its JSON; the exit status.
template <typename Report>
int finish(const Report& report, const std::string& json) {
  std::cout << sim_servo::summaryText(report);
  if (!json.empty()) {
    std::ofstream out(json);
    out << sim_servo::toJson(report);
    if (!out) return sim_util::complain(kCommand, json + ": cannot write", kFailure);
  }
  return report.passed() ? kSuccess : kFailure;
}

int runServoCheck(const std::vector<std::string>& args) {
  sim_servo::ServoCheckOptions o;
  std::ostringstream tight;
  tight << servo::kTightKeyframeLoss;  // "0.15"
  std::string scene_name = "shape_sorting", trials_text = "50", seed_text = "0", flow_text = "dis",
              offset_text = "0.03", yaw_text = "15", threshold_text = tight.str();
  std::string keyframe_text, json, resolution = "256x256", target_text, move_block_text, live_seed_text, parts_text,
              fault_text, erosion_text, flatten_text;
  bool consistency = false;
  ArgParser parser(kCommand + " --object NAME [options]",
                   "Closed-loop servo check: records an expert demonstration of the block, then\n"
                   "per trial commands the TCP to the demo's first servoed keyframe displaced by a seeded\n"
                   "offset and servoes back (observe, KeyframeServo step, command the TCP, advance until\n"
                   "reached). A trial succeeds when the servo converged within 2 mm and 1 degree of the\n"
                   "keyframe's recorded TCP pose. Exit status 0 when at least 95 % succeed, 1 otherwise,\n"
                   "2 on invalid input.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene (default shape_sorting)");
  parser.option("--object", &o.object, "NAME", "block the demonstration picks (square, circle, triangle)");
  parser.option("--trials", &trials_text, "N", "number of trials (default 50)");
  parser.option("--seed", &seed_text, "N", "scene seed of the demonstration and seed of the offsets (default 0)");
  parser.option("--flow", &flow_text, "SPEC", "optical flow, e.g. dis:preset=fast (default dis, preset medium)");
  parser.option("--max-offset-m", &offset_text, "M", "largest |dx| and |dy| of the start (default 0.03)");
  parser.option("--max-yaw-deg", &yaw_text, "DEG", "largest |yaw| of the start (default 15)");
  parser.option("--threshold", &threshold_text, "LOSS",
                "keyframe loss threshold (default " + threshold_text + ", the tight one: about 1.5 mm)");
  parser.option("--keyframe", &keyframe_text, "K",
                "servo to the demo's K-th keyframe (0 = frame 0) instead of the first servoed one");
  parser.option("--target", &target_text, "K",
                "servo to the grasp part's K-th servo target (0 = frame 0, 1 = above the block, 2 = before the close)");
  parser.option("--resolution", &resolution, "WxH", "wrist camera resolution (default 256x256)");
  parser.flag("--scene-per-trial", &o.scene_per_trial,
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
  if (auto exit_code = parser.parseOrExit(args, kCommand)) return *exit_code;
  if (o.object.empty()) return sim_util::complain(kCommand, "--object is required");
  if (!sim_util::parseSeed(seed_text, o.seed) || !sim_util::parseSeed(trials_text, o.trials) || o.trials == 0 ||
      o.trials > 100000)
    return sim_util::complain(kCommand, "--seed must be a non-negative integer and --trials a positive one");
  if (!sim_util::parseNumber(offset_text, o.max_offset_m) || o.max_offset_m < 0 || o.max_offset_m > 0.2 ||
      !sim_util::parseNumber(yaw_text, o.max_yaw_deg) || o.max_yaw_deg < 0 || o.max_yaw_deg > 90 ||
      !sim_util::parseNumber(threshold_text, o.threshold) || o.threshold <= 0)
    return sim_util::complain(kCommand, "--max-offset-m must be in [0, 0.2], --max-yaw-deg in [0, 90] and --threshold > 0");
  if (!sim_util::parseOptionalSeed(keyframe_text, o.keyframe))
    return sim_util::complain(kCommand, "--keyframe '" + keyframe_text + "' is not a non-negative integer");
  if (!sim_util::parseOptionalSeed(target_text, o.target))
    return sim_util::complain(kCommand, "--target '" + target_text + "' is not a non-negative integer");
  if (!sim_util::parseResolution(resolution, o.width_px, o.height_px))
    return sim_util::complain(kCommand, "--resolution '" + resolution + "' is not WxH with 16..4096 pixels");
  if (!move_block_text.empty()) {
    const std::size_t comma = move_block_text.find(',');
    double turn_deg = 0;
    if (comma == std::string::npos || !sim_util::parseNumber(move_block_text.substr(0, comma), o.live.max_shift_m) ||
        !sim_util::parseNumber(move_block_text.substr(comma + 1), turn_deg) || o.live.max_shift_m < 0 ||
        o.live.max_shift_m > 0.1 || turn_deg < 0 || turn_deg > 90)
      return sim_util::complain(kCommand, "--move-block '" + move_block_text +
                                              "' is not M,DEG with M in [0, 0.1] metres and DEG in [0, 90] degrees");
    o.live.max_turn_rad = turn_deg * M_PI / 180;
  }
  if (!sim_util::parseOptionalSeed(live_seed_text, o.live_seed))
    return sim_util::complain(kCommand, "--live-seed '" + live_seed_text + "' is not a non-negative integer");
  for (std::size_t start = 0; !parts_text.empty() && start <= parts_text.size();) {
    const std::size_t comma = std::min(parts_text.find(',', start), parts_text.size());
    o.parts.push_back(parts_text.substr(start, comma - start));
    if (o.parts.back().empty())
      return sim_util::complain(kCommand, "--parts '" + parts_text + "' has an empty part name");
    start = comma + 1;
  }
  if (!fault_text.empty() && o.parts.empty())
    return sim_util::complain(kCommand, "--fault needs --parts (a drop happens while carrying)");
  try {
    if (!fault_text.empty()) o.fault = sim::parseFaultSpec(fault_text);
  } catch (const std::exception& e) {
    return sim_util::complain(kCommand, "--fault: " + std::string(e.what()));
  }
  std::optional<std::uint64_t> erosion, flatten;
  if (!sim_util::parseOptionalSeed(erosion_text, erosion) || erosion > 20u || !sim_util::parseOptionalSeed(flatten_text, flatten) || flatten > 100u)
    return sim_util::complain(kCommand, "--mask-erosion takes 0..20 and --flatten 0..100 pixels");
  if (erosion) o.match.correspondences.mask_erosion_px = static_cast<int>(*erosion);
  if (flatten) o.match.flatten_background_px = static_cast<int>(*flatten);
  o.match.check_consistency = o.match.check_consistency || consistency;
  std::unique_ptr<servo::OpticalFlow> flow;
  try {
    flow = servo::makeOpticalFlow(flow_text);
  } catch (const std::exception& e) {
    return sim_util::complain(kCommand, "--flow: " + std::string(e.what()));
  }
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(scene_name));
    scene.blockIndex(o.object);
    const std::string flow_name = flow->spec().toString();
    if (!o.parts.empty()) {
      std::cout << sim_servo::partHeaderLine(scene.name, flow_name, o);
      return finish(sim_servo::runPartCheck(scene, *flow, o,
                                            [](const auto& trial) { std::cout << sim_servo::trialLine(trial); }),
                    json);
    }
    std::cout << sim_servo::headerLine(scene.name, flow_name, o);
    return finish(sim_servo::runServoCheck(scene, *flow, o,
                                           [&](const auto& trial) { std::cout << sim_servo::trialLine(trial, o); }),
                  json);
  } catch (const sim_servo::FrameChoiceError& e) {
    const std::string option = o.target ? "--target " + target_text : "--keyframe " + keyframe_text;
    return sim_util::complain(kCommand, option + ": " + e.what(), kFailure);
  } catch (const std::exception& e) {
    return sim_util::complain(kCommand, e.what(), dynamic_cast<const sim::SceneError*>(&e) ? kInvalidInput : kFailure);
  }
}

const bool registered = registerCommand(
    {"sim servo-check", "closed-loop servo check: success rate within 2 mm / 1 deg", &runServoCheck});

}  // namespace
}  // namespace servotree::cli
