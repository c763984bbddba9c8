// What `eval` and `eval merge` print: the report of a results folder, and invalid input.
#pragma once

#include <filesystem>
#include <string>

#include "servotree/eval/config.hpp"

namespace servotree::cli {

/// Writes the report files of `dir` from its finished episodes, prints summary.md and what was
/// written. Returns kSuccess when every episode of `config` is done, kFailure otherwise.
int printReport(const std::filesystem::path& dir, const eval::EvalConfig& config);

/// Prints "servotree eval: MESSAGE" to stderr; returns kInvalidInput.
int invalidEvalInput(const std::string& message);

}  // namespace servotree::cli
