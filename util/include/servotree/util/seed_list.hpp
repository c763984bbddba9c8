// Seeds as users type them: one seed ("7") and lists of seeds and ranges ("0-4,7,10-12"), read
// the same way by every command that takes them (`record --seeds`, `eval --seeds`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace servotree::util {

/// The most seeds one list may name: far more than any pool or evaluation needs, and it stops
/// "0-99999999999" from filling memory before anything runs.
inline constexpr std::size_t kMaxSeeds = 100000;

/// A non-negative decimal seed of at most 19 digits; false when `text` is anything else.
bool parseSeed(const std::string& text, std::uint64_t& seed);

/// "A-B" (both included), "A,B,C" or a mix ("0-4,7,10-12"), in the given order with repeats
/// dropped. False with `error` saying what is wrong (without the option's name, which the caller
/// puts in front).
bool parseSeedList(const std::string& text, std::vector<std::uint64_t>& seeds, std::string& error);

}  // namespace servotree::util
