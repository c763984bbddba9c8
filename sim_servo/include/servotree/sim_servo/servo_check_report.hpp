// What `servotree sim servo-check` prints and writes, made from the checks' results
// (servo_check.hpp): the line that names the check, one line per trial, the summary, and the
// JSON report (every trial and the summary; numbers to 6 significant digits, null when not
// finite; docs/servo.md). Lines end with '\n'.
#pragma once

#include <string>

#include "servotree/sim_servo/servo_check.hpp"

namespace servotree::sim_servo {

/// "servo check: shape_sorting, square, 50 trials, seed 0, flow dis, start offset up to 3 cm and
/// 15 deg, threshold 0.15".
std::string headerLine(const std::string& scene, const std::string& flow, const ServoCheckOptions& options);
/// "trial   0 seed 0 live 0 frame 0 start (+12.3, -4.5) mm +6.7 deg: ok   converged after 4 steps ...".
std::string trialLine(const ServoCheckTrial& trial, const ServoCheckOptions& options);
/// The success rate, the trials reported converged outside the tolerance, the median steps, the
/// final errors and the wall time.
std::string summaryText(const ServoCheckReport& report);
std::string toJson(const ServoCheckReport& report);

/// "part replay check: shape_sorting, square, parts grasp,insert, 50 trials, seed 0, flow dis".
std::string partHeaderLine(const std::string& scene, const std::string& flow, const ServoCheckOptions& options);
/// The block's move, the verdict, the ticks and every converged keyframe's error ("!" outside
/// 2 mm / 1 degree).
std::string trialLine(const PartCheckTrial& trial);
/// Grasped, inserted, the verdicts, the converged keyframes, the tight ones' errors per anchor
/// and the wall time.
std::string summaryText(const PartCheckReport& report);
std::string toJson(const PartCheckReport& report);

}  // namespace servotree::sim_servo
