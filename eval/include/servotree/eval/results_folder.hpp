// An evaluation's results folder (docs/eval.md, "Resuming"): DIR/config.json says which
// evaluation it holds, so a rerun of the same command resumes it and any other evaluation is
// refused, naming the fields that differ, before any episode runs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

/// DIR/config.json read back; nothing, with `error` naming the file, when it is missing or is
/// not an evaluation's configuration.
std::optional<EvalConfig> readConfig(const std::filesystem::path& dir, std::string& error);

/// Makes `dir` the folder of `config`: a folder holding this very evaluation (shard included)
/// is kept as it is; a new or empty folder gets its config.json. False with `error` set for a
/// folder of another evaluation, a non-empty folder without config.json or a file. Throws
/// (std::filesystem_error, std::runtime_error) when the folder cannot be made or written.
bool claimFolder(const std::filesystem::path& dir, const EvalConfig& config, std::string& error);

}  // namespace servotree::eval
