#include "servotree/util/seed_list.hpp"

#include <set>

namespace servotree::util {

bool parseSeed(const std::string& text, std::uint64_t& seed) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19) return false;
  seed = std::stoull(text);
  return true;
}

bool parseSeedList(const std::string& text, std::vector<std::uint64_t>& seeds, std::string& error) {
  seeds.clear();
  const std::string expected = "expected A-B, A,B,C or a mix such as 0-4,7";
  if (text.empty()) {
    error = "empty (" + expected + ")";
    return false;
  }
  std::set<std::uint64_t> seen;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) {
      error = "empty item (" + expected + ")";
      return false;
    }
    std::uint64_t first = 0, last = 0;
    const std::size_t dash = item.find('-');
    const bool ok = dash == std::string::npos
                        ? parseSeed(item, first) && parseSeed(item, last)
                        : parseSeed(item.substr(0, dash), first) && parseSeed(item.substr(dash + 1), last);
    if (!ok) {
      error = "'" + item + "' is neither a seed N nor a range A-B of non-negative integers";
      return false;
    }
    if (last < first) {
      error = "range " + item + " runs backwards (A-B needs A <= B)";
      return false;
    }
    if (last - first >= kMaxSeeds) {
      error = "range " + item + " has more than " + std::to_string(kMaxSeeds) + " seeds";
      return false;
    }
    for (std::uint64_t s = first;; ++s) {
      if (seen.insert(s).second) seeds.push_back(s);
      if (s == last) break;
    }
    if (seeds.size() > kMaxSeeds) {
      error = "more than " + std::to_string(kMaxSeeds) + " seeds";
      return false;
    }
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

}  // namespace servotree::util
