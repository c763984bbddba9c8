// The summary of an evaluation (docs/eval.md, summary.json): per variant the success on the
// first block and on all blocks, the blocks inserted, with 95 % Wilson intervals, the step
// verdicts and failure causes, the mean servo steps per step index; and the wall times.
// Everything is a count over the rows, in the configuration's variant order.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

/// The summary (summary.json) of the rows (rowsOf(episodes)) and their episodes' records.
nlohmann::json summarise(const EvalConfig& config, const std::vector<nlohmann::json>& rows,
                         const std::vector<nlohmann::json>& episodes);

}  // namespace servotree::eval
