// What the evaluation's tests share: reading a result file, and the rows of steps.csv without
// the wall times (the last two columns, the only ones that may differ between two runs of the
// same episodes).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace servotree::eval_tests {

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string rowsWithoutWallTime(const std::filesystem::path& dir) {
  std::istringstream in(readText(dir / "steps.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const std::string without_step_wall = line.substr(0, line.rfind(','));
    out += without_step_wall.substr(0, without_step_wall.rfind(',')) + "\n";
  }
  return out;
}

}  // namespace servotree::eval_tests
