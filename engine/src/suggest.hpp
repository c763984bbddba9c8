// "Did you mean ...?" for unknown node IDs and ports.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace servotree::bt::detail {

/// Up to three of `candidates` closest to `word` (case-insensitive edit distance), best first.
std::vector<std::string> closestNames(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'A', 'B'?)" or "" when nothing is close.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

/// "a, b, c" (or "none").
std::string joinNames(const std::vector<std::string>& names);

}  // namespace servotree::bt::detail
