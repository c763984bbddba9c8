// The report's plots (private to eval/): success, failure causes and servo steps per variant,
// drawn by gnuplot from data files and a script under DIR/plots.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace servotree::eval {

/// Writes DIR/plots/{success,failures,servo_steps}.dat and plots.gp for `summary` and runs
/// gnuplot in `dir` (success.png, failures.png, servo_steps.png). Returns a note for the user
/// when the plots could not be drawn (no gnuplot, or it failed), else an empty string.
std::string writePlots(const std::filesystem::path& dir, const nlohmann::json& summary);

}  // namespace servotree::eval
