// The rows of an evaluation (docs/eval.md, steps.csv and steps.jsonl): one per (episode, step),
// the step's fields with its episode's repeated on each, and why the step failed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace servotree::eval {

/// The step verdicts, in the order the summary lists them.
inline const std::vector<std::string> kVerdicts = {"inserted", "jammed", "wrong_hole", "dropped", "not_grasped",
                                                   "out_of_time"};
/// The failure causes (docs/eval.md, "Failure causes"), in the order the summary and the failure
/// plot list them.
inline const std::vector<std::string> kCauses = {"wrong_block",   "servo_failed",  "converged_off",    "no_selection",
                                                 "grasp_slipped", "forced_drop",   "insertion_missed", "out_of_time"};

/// Why a step failed, from its row alone (what the simulator saw and which node gave up): one of
/// kCauses, or empty when the step inserted its block.
std::string causeOf(const nlohmann::json& row);

/// The rows of the episodes' records, in their order: one per step, with the episode's fields
/// (seed, variant, blocks inserted at the end, ...) and the step's cause.
std::vector<nlohmann::json> rowsOf(const std::vector<nlohmann::json>& episodes);

}  // namespace servotree::eval
