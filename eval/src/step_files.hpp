// The report's files of rows (private to eval/): steps.csv, steps.jsonl and, with --features,
// training.csv; each written atomically.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

namespace servotree::eval {

/// steps.csv: one line per row, the columns of docs/eval.md in order, CSV-quoted where needed.
void writeStepsCsv(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows);
/// steps.jsonl: one row per line, as JSON.
void writeStepsJsonLines(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows);
/// training.csv, the learned distance's training set: per step, the followed (selected)
/// candidate's three distances and whether the step inserted its block.
void writeTrainingSet(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows);

}  // namespace servotree::eval
