// How fuzz_xml turns one fuzzer input into a set of tree files, so that the fuzzer reaches
// what a single small buffer cannot: documents that <include> each other, and large or deeply
// repetitive documents (long values, chains of nested SubTrees, include fan-out).
//   - "\n=====\n" separates files: the first is the main document "0.xml", the next "1.xml",
//     and so on (at most 8), so `<include path="1.xml"/>` finds the second one.
//   - "<<<REPEAT N>>>unit<<<END>>>" is replaced by N copies of unit (N up to 5000), with "$i"
//     in each copy replaced by its index and "$j" by the index + 1: a SubTree chain is
//     <<<REPEAT 900>>><BehaviorTree ID="T$i"><SubTree ID="T$j"/></BehaviorTree><<<END>>>.
// The expanded input is cut at 24 MiB, over the engine's 16 MiB document limit so that the
// limit itself is exercised.
#pragma once

#include <charconv>
#include <string>
#include <string_view>
#include <vector>

namespace servotree::fuzz {

inline constexpr std::string_view kFileSeparator = "\n=====\n";
inline constexpr std::size_t kMaxFiles = 8;
inline constexpr std::size_t kMaxRepeat = 5000;
inline constexpr std::size_t kMaxExpandedBytes = std::size_t{24} << 20;

/// `unit` with "$i" replaced by `index` and "$j" by `index + 1`.
inline std::string numbered(std::string_view unit, std::size_t index) {
  std::string out;
  for (std::size_t k = 0; k < unit.size(); ++k) {
    if (unit[k] == '$' && k + 1 < unit.size() && (unit[k + 1] == 'i' || unit[k + 1] == 'j')) {
      out += std::to_string(unit[k + 1] == 'i' ? index : index + 1);
      ++k;
    } else {
      out += unit[k];
    }
  }
  return out;
}

/// `text` with every REPEAT region expanded (see the header comment).
inline std::string expandRepeats(std::string_view text) {
  constexpr std::string_view open = "<<<REPEAT ", close = ">>>", end = "<<<END>>>";
  std::string out;
  while (out.size() < kMaxExpandedBytes) {
    const std::size_t start = text.find(open);
    if (start == std::string_view::npos) break;
    out.append(text.substr(0, start));
    text.remove_prefix(start + open.size());
    std::size_t count = 0;
    auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), count);
    const std::size_t digits = std::size_t(ptr - text.data());
    if (error != std::errc() || text.substr(digits, close.size()) != close) continue;  // not a region: dropped
    text.remove_prefix(digits + close.size());
    const std::size_t unit_end = text.find(end);
    const std::string_view unit = text.substr(0, unit_end);
    for (std::size_t i = 0; i < std::min(count, kMaxRepeat) && out.size() < kMaxExpandedBytes; ++i)
      out += numbered(unit, i);
    text.remove_prefix(unit_end == std::string_view::npos ? text.size() : unit_end + end.size());
  }
  out.append(text.substr(0, kMaxExpandedBytes - std::min(out.size(), kMaxExpandedBytes)));
  if (out.size() > kMaxExpandedBytes) out.resize(kMaxExpandedBytes);
  return out;
}

/// The files of one input: the main document first.
inline std::vector<std::string> splitFiles(std::string_view input) {
  std::vector<std::string> files;
  while (files.size() + 1 < kMaxFiles) {
    const std::size_t cut = input.find(kFileSeparator);
    if (cut == std::string_view::npos) break;
    files.push_back(expandRepeats(input.substr(0, cut)));
    input.remove_prefix(cut + kFileSeparator.size());
  }
  files.push_back(expandRepeats(input));
  return files;
}

}  // namespace servotree::fuzz
