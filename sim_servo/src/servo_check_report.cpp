#include "servotree/sim_servo/servo_check_report.hpp"

#include <iomanip>
#include <sstream>

#include "servotree/util/json_text.hpp"

namespace servotree::sim_servo {

namespace {

using util::jsonString;

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

// The parts joined by commas ("grasp,insert").
std::string partList(const std::vector<std::string>& parts) {
  std::string list;
  for (const std::string& p : parts) list += (list.empty() ? "" : ",") + p;
  return list;
}

const char* jsonBool(bool b) { return b ? "true" : "false"; }

double degrees(double rad) { return rad * 180 / M_PI; }

// The block's move as the trial lines print it: "(+12.3, -4.5) mm +6.7 deg".
void printMove(std::ostream& out, const BlockMove& m) {
  out << "(" << std::fixed << std::setprecision(1) << std::showpos << m.dx_m * 1000 << ", " << m.dy_m * 1000
      << ") mm " << degrees(m.dyaw_rad) << " deg" << std::noshowpos << std::defaultfloat;
}

// The fields every trial's JSON row starts with.
void jsonTrialStart(std::ostream& out, std::uint64_t trial, std::uint64_t scene_seed, std::uint64_t live_seed,
                    const BlockMove& m) {
  out << (trial ? ",\n" : "") << "    {\"trial\": " << trial << ", \"scene_seed\": " << scene_seed
      << ", \"live_seed\": " << live_seed << ", \"block_dx_m\": " << jsonNumber(m.dx_m)
      << ", \"block_dy_m\": " << jsonNumber(m.dy_m) << ", \"block_dyaw_deg\": " << jsonNumber(degrees(m.dyaw_rad));
}

}  // namespace

std::string headerLine(const std::string& scene, const std::string& flow, const ServoCheckOptions& o) {
  std::ostringstream s;
  s << "servo check: " << scene << ", " << o.object << ", " << o.trials << " trials, seed " << o.seed << ", flow "
    << flow << ", start offset up to " << o.max_offset_m * 100 << " cm and " << o.max_yaw_deg << " deg, threshold "
    << o.threshold << "\n";
  return s.str();
}

std::string trialLine(const ServoCheckTrial& trial, const ServoCheckOptions& options) {
  const TrialResult& r = trial.result;
  const TrialOffset& offset = trial.offset;
  std::ostringstream s;
  s << "trial " << std::setw(3) << trial.trial << " seed " << trial.scene_seed << " live " << r.live_seed;
  if (options.live.movesBlock()) {
    s << " block moved ";
    printMove(s, r.block_move);
  }
  s << " frame " << trial.frame << " start (" << std::fixed << std::setprecision(1) << std::showpos
    << offset.dx_m * 1000 << ", " << offset.dy_m * 1000 << ") mm " << degrees(offset.dyaw_rad) << " deg"
    << std::noshowpos << ": " << (trial.success ? "ok  " : "FAIL") << " " << r.status << " after " << r.steps
    << " steps (" << r.fit_failures << " without fit), error " << std::setprecision(2) << r.error_mm << " mm "
    << std::showpos << r.yaw_error_deg << std::noshowpos << " deg" << (r.reason.empty() ? "" : " [" + r.reason + "]")
    << "\n";
  return s.str();
}

std::string summaryText(const ServoCheckReport& report) {
  const std::size_t trials = report.trials.size();
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << "success within 2 mm / 1 deg: " << report.successes << "/" << trials
    << " (" << report.successPercent() << " %)\n"
    << "reported converged while outside 2 mm / 1 deg: " << report.converged_outside << "/" << trials << "\n"
    << "median steps: " << report.median_steps_successful << " (successful trials), " << report.median_steps
    << " (all)\n"
    << std::setprecision(2) << "final position error: median " << report.median_error_mm << " mm, max "
    << report.max_error_mm << " mm\n"
    << "final yaw error: median " << report.median_yaw_error_deg << " deg, max " << report.max_yaw_error_deg
    << " deg\n"
    << std::setprecision(1) << "wall time " << report.wall_s << " s\n";
  return s.str();
}

std::string toJson(const ServoCheckReport& report) {
  const ServoCheckOptions& o = report.options;
  std::ostringstream s;
  s << "{\n  \"scene\": " << jsonString(report.scene) << ",\n  \"object\": " << jsonString(o.object)
    << ",\n  \"seed\": " << o.seed << ",\n  \"scene_per_trial\": " << jsonBool(o.scene_per_trial)
    << ",\n  \"flow\": " << jsonString(report.flow) << ",\n  \"max_offset_m\": " << jsonNumber(o.max_offset_m)
    << ",\n  \"max_yaw_deg\": " << jsonNumber(o.max_yaw_deg) << ",\n  \"threshold\": " << jsonNumber(o.threshold)
    << ",\n  \"trials\": " << report.trials.size() << ",\n  \"successes\": " << report.successes
    << ",\n  \"converged_outside\": " << report.converged_outside
    << ",\n  \"success_rate\": " << jsonNumber(report.successPercent() / 100)
    << ",\n  \"median_steps_successful\": " << jsonNumber(report.median_steps_successful)
    << ",\n  \"median_steps\": " << jsonNumber(report.median_steps)
    << ",\n  \"median_error_mm\": " << jsonNumber(report.median_error_mm)
    << ",\n  \"max_error_mm\": " << jsonNumber(report.max_error_mm)
    << ",\n  \"median_yaw_error_deg\": " << jsonNumber(report.median_yaw_error_deg)
    << ",\n  \"max_yaw_error_deg\": " << jsonNumber(report.max_yaw_error_deg) << ",\n  \"results\": [\n";
  for (const ServoCheckTrial& trial : report.trials) {
    const TrialResult& r = trial.result;
    jsonTrialStart(s, trial.trial, trial.scene_seed, r.live_seed, r.block_move);
    s << ", \"frame\": " << trial.frame << ", \"dx_m\": " << jsonNumber(trial.offset.dx_m)
      << ", \"dy_m\": " << jsonNumber(trial.offset.dy_m) << ", \"dyaw_deg\": " << jsonNumber(degrees(trial.offset.dyaw_rad))
      << ", \"success\": " << jsonBool(trial.success) << ", \"status\": " << jsonString(r.status)
      << ", \"reason\": " << jsonString(r.reason) << ", \"steps\": " << r.steps
      << ", \"fit_failures\": " << r.fit_failures << ", \"control_periods\": " << r.control_periods
      << ", \"error_mm\": " << jsonNumber(r.error_mm) << ", \"yaw_error_deg\": " << jsonNumber(r.yaw_error_deg)
      << ", \"rotation_error_deg\": " << jsonNumber(r.rotation_error_deg)
      << ", \"last_loss\": " << jsonNumber(r.last_loss) << ", \"block_drift_mm\": " << jsonNumber(r.block_drift_mm)
      << "}";
  }
  s << "\n  ]\n}\n";
  return s.str();
}

std::string partHeaderLine(const std::string& scene, const std::string& flow, const ServoCheckOptions& o) {
  std::ostringstream s;
  s << "part replay check: " << scene << ", " << o.object << ", parts " << partList(o.parts) << ", " << o.trials
    << " trials, seed " << o.seed << ", flow " << flow << "\n";
  return s.str();
}

std::string trialLine(const PartCheckTrial& trial) {
  const PartReplayResult& r = trial.result;
  std::ostringstream s;
  s << "trial " << std::setw(3) << trial.trial << " seed " << trial.scene_seed << " live " << r.live_seed
    << " moved ";
  printMove(s, r.block_move);
  s << ": " << r.verdict << (r.grasped ? "" : " (not grasped)") << ", " << r.ticks << " ticks; keyframes";
  for (const KeyframeError& e : r.keyframes)
    s << " " << e.part[0] << e.frame << (e.place ? "p" : "o") << "=" << std::fixed << std::setprecision(1)
      << e.error_mm << "mm/" << std::setprecision(2) << e.yaw_error_deg << "deg" << (withinTolerance(e) ? "" : "!")
      << std::defaultfloat;
  s << (r.reason.empty() ? "" : " [" + r.failed_part + ": " + r.reason + "]") << "\n";
  return s.str();
}

std::string summaryText(const PartCheckReport& report) {
  const std::size_t trials = report.trials.size();
  std::ostringstream s;
  s << "grasped: " << report.grasped << "/" << trials << "\ninserted in the right hole: " << report.inserted << "/"
    << trials << "\nverdicts:";
  for (const auto& [verdict, n] : report.verdicts)
    if (n) s << " " << verdict << " " << n;
  s << "\nconverged keyframes: " << report.keyframes << ", of which tight " << report.tight
    << "; tight ones outside 2 mm / 1 deg: " << report.tight_outside << ", loose ones outside: " << report.loose_outside
    << "\n";
  for (const TightKeyframeErrors& t : report.tight_errors)
    s << std::fixed << std::setprecision(2) << "tight keyframes on the " << t.anchor << ": error median " << t.median_mm
      << " mm, max " << t.max_mm << " mm; yaw median " << t.median_yaw_deg << " deg, max " << t.max_yaw_deg
      << " deg\n";
  s << std::fixed << std::setprecision(1) << "wall time " << report.wall_s << " s\n";
  return s.str();
}

std::string toJson(const PartCheckReport& report) {
  const ServoCheckOptions& o = report.options;
  std::ostringstream s;
  s << "{\n  \"scene\": " << jsonString(report.scene) << ",\n  \"object\": " << jsonString(o.object)
    << ",\n  \"parts\": " << jsonString(partList(o.parts)) << ",\n  \"seed\": " << o.seed
    << ",\n  \"trials\": " << report.trials.size() << ",\n  \"grasped\": " << report.grasped
    << ",\n  \"inserted\": " << report.inserted << ",\n  \"converged_keyframes\": " << report.keyframes
    << ",\n  \"tight_keyframes\": " << report.tight << ",\n  \"tight_outside\": " << report.tight_outside
    << ",\n  \"loose_outside\": " << report.loose_outside << ",\n  \"results\": [\n";
  for (const PartCheckTrial& trial : report.trials) {
    const PartReplayResult& r = trial.result;
    jsonTrialStart(s, trial.trial, trial.scene_seed, r.live_seed, r.block_move);
    s << ", \"verdict\": " << jsonString(r.verdict) << ", \"grasped\": " << jsonBool(r.grasped)
      << ", \"failed_part\": " << jsonString(r.failed_part) << ", \"reason\": " << jsonString(r.reason)
      << ", \"ticks\": " << r.ticks << ", \"keyframes\": [";
    for (std::size_t i = 0; i < r.keyframes.size(); ++i) {
      const KeyframeError& e = r.keyframes[i];
      s << (i ? ", " : "") << "{\"part\": " << jsonString(e.part) << ", \"frame\": " << e.frame
        << ", \"anchor\": \"" << (e.place ? "place" : "object") << "\", \"threshold\": " << jsonNumber(e.threshold)
        << ", \"threshold_used\": " << jsonNumber(e.threshold_used) << ", \"loss\": " << jsonNumber(e.loss)
        << ", \"error_mm\": " << jsonNumber(e.error_mm) << ", \"yaw_error_deg\": " << jsonNumber(e.yaw_error_deg)
        << "}";
    }
    s << "]}";
  }
  s << "\n  ]\n}\n";
  return s.str();
}

}  // namespace servotree::sim_servo
