// summary.md (private to eval/): the summary's figures as Markdown tables for people.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

/// The text of summary.md for `summary` (summarise()) of the evaluation `config`.
std::string summaryMarkdown(const EvalConfig& config, const nlohmann::json& summary);

}  // namespace servotree::eval
