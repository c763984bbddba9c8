// The record of one finished episode, DIR/episodes/VARIANT/SEED.json (docs/eval.md): its
// `servotree run --result`, exit status and wall time, written whole or not at all, so that the
// records in a folder are exactly the episodes done.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

/// Where an episode's record lives: DIR/episodes/VARIANT/SEED.json.
std::filesystem::path episodeFile(const std::filesystem::path& dir, const std::string& variant, std::uint64_t seed);

/// The record of one finished episode, or null when the file is missing or is not a whole record
/// of this (variant, seed).
nlohmann::json readEpisode(const std::filesystem::path& dir, const std::string& variant, std::uint64_t seed);

/// Writes `record` as the episode's file (util::writeFileAtomically). Throws std::runtime_error
/// when it cannot.
void writeEpisode(const std::filesystem::path& dir, const std::string& variant, std::uint64_t seed,
                  const nlohmann::json& record);

/// The record of an episode that never finished (`why`: "killed by signal 11 (Segmentation
/// fault)", "ran past the episode time limit of 1800 s"): a failure with no steps, result
/// "unfinished" set to `why`, so that the summary counts it against the rates and says how many
/// there were. A rerun keeps it, as it keeps every record.
nlohmann::json unfinishedEpisode(std::uint64_t seed, const std::string& variant, const std::string& why,
                                 int exit_status, double wall_s);

/// True for a record made by unfinishedEpisode().
bool isUnfinished(const nlohmann::json& record);

/// The records of the configuration's shard found in `dir`, in its episode order; `missing`
/// counts the episodes without one.
std::vector<nlohmann::json> finishedEpisodes(const std::filesystem::path& dir, const EvalConfig& config,
                                             std::size_t& missing);

}  // namespace servotree::eval
