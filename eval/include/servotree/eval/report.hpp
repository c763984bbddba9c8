// The files an evaluation writes from its finished episodes (docs/eval.md): one row per
// (episode, step) in steps.csv and steps.jsonl, the success figures with 95 % Wilson intervals
// in summary.md and summary.json, the plots (gnuplot) and, with --features, training.csv.
// Everything is computed from the rows, in the configuration's episode order, so the files do
// not depend on how the episodes ran.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

/// Writes steps.csv, steps.jsonl, summary.json, summary.md, training.csv (config.features) and
/// the plots into `dir`. Returns a note for the user when the plots could not be drawn (no
/// gnuplot), else an empty string. Throws std::runtime_error when a file cannot be written.
std::string writeReport(const std::filesystem::path& dir, const EvalConfig& config,
                        const std::vector<nlohmann::json>& episodes);

}  // namespace servotree::eval
