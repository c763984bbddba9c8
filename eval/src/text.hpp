// How the evaluation's files and messages write numbers and lists (private to eval/).
#pragma once

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace servotree::eval {

/// `value` with `digits` digits after the point ("0.250").
inline std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

/// "a, b, c".
inline std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : ", ") + w;
  return text;
}

}  // namespace servotree::eval
