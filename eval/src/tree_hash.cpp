#include "servotree/eval/tree_hash.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace servotree::eval {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// FNV-1a, 64 bit: only to tell one tree text from another, not for security.
void fnv(std::uint64_t& h, const std::string& text) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
}

void hashRecursively(const fs::path& file, std::uint64_t& h, std::set<fs::path>& seen) {
  const fs::path canonical = fs::weakly_canonical(file);
  if (!seen.insert(canonical).second) return;
  const std::string text = readFile(canonical);
  fnv(h, canonical.filename().string());
  fnv(h, text);
  static const std::regex include(R"re(<include\s+path\s*=\s*"([^"]+)")re");
  for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
    const fs::path included = canonical.parent_path() / (*it)[1].str();
    if (fs::exists(included)) hashRecursively(included, h, seen);
  }
}

}  // namespace

std::string hashTreeFiles(const std::string& tree_file) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::set<fs::path> seen;
  hashRecursively(tree_file, h, seen);
  std::ostringstream hex;
  hex << std::hex << h;
  return hex.str();
}

}  // namespace servotree::eval
