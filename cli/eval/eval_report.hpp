// The files an evaluation writes from its finished episodes (docs/eval.md): one row per
// (episode, step) in steps.csv and steps.jsonl, the success figures with 95 % Wilson intervals
// in summary.md and summary.json, and the plots (gnuplot). Everything is computed from the rows,
// in the configuration's episode order, so the files do not depend on how the episodes ran.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval_config.hpp"

namespace servotree::cli::eval {

/// A 95 % Wilson score interval for k successes out of n (both 0 when n is 0).
struct Interval {
  double low = 0, high = 0;
};
Interval wilson(long successes, long n);

/// Where an episode's record lives: DIR/episodes/VARIANT/SEED.json.
std::filesystem::path episodeFile(const std::filesystem::path& dir, const std::string& variant, std::uint64_t seed);

/// The record of one finished episode, or null when the file is missing or is not a whole record
/// of this (variant, seed).
nlohmann::json readEpisode(const std::filesystem::path& dir, const std::string& variant, std::uint64_t seed);

/// Writes `text` to `file` through a temporary file and a rename, so `file` is either the old
/// or the whole new text. Throws std::runtime_error when it cannot.
void writeAtomically(const std::filesystem::path& file, const std::string& text);

/// The rows of the episodes: one per step, with the episode's fields (seed, variant, blocks
/// inserted at the end, ...) repeated on each.
std::vector<nlohmann::json> rowsOf(const EvalConfig& config, const std::vector<nlohmann::json>& episodes);

/// The summary (summary.json) of the rows.
nlohmann::json summarise(const EvalConfig& config, const std::vector<nlohmann::json>& rows,
                         const std::vector<nlohmann::json>& episodes);

/// Writes steps.csv, steps.jsonl, summary.json, summary.md and the plots into `dir`. Returns a
/// note for the user when the plots could not be drawn (no gnuplot), else an empty string.
std::string writeReport(const std::filesystem::path& dir, const EvalConfig& config,
                        const std::vector<nlohmann::json>& episodes);

}  // namespace servotree::cli::eval
