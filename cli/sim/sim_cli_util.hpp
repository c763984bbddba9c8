// Helpers shared by the simulation subcommands (header-only: cli/ builds cli/sim/cmd_*.cpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "command.hpp"
#include "servotree/util/seed_list.hpp"

namespace servotree::cli::sim_util {

/// A non-negative decimal seed (util::parseSeed, the one every command reads seeds with).
using util::parseSeed;

/// An optional non-negative decimal integer: true and `value` unset for empty text, true and
/// `value` set for a seed, false for anything else.
inline bool parseOptionalSeed(const std::string& text, std::optional<std::uint64_t>& value) {
  std::uint64_t v = 0;
  if (text.empty()) return true;
  if (!parseSeed(text, v)) return false;
  value = v;
  return true;
}

/// A whole finite decimal number ("0.03", "1e-2"); false for anything else.
inline bool parseNumber(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

/// "256x256" -> width, height; false when malformed or outside 16..4096.
inline bool parseResolution(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  if (x == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    width = std::stoi(text.substr(0, x), &a);
    height = std::stoi(text.substr(x + 1), &b);
    if (a != x || b != text.size() - x - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return width >= 16 && width <= 4096 && height >= 16 && height <= 4096;
}

/// Writes an RGB (not BGR) image; throws std::runtime_error naming the file on failure.
inline void writeRgb(const std::string& path, const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error(path + ": cannot write image (check the folder and the extension)");
}

/// Prints "COMMAND: MESSAGE" on standard error and returns `status` (invalid input unless told).
inline int complain(const std::string& command, const std::string& message, int status = kInvalidInput) {
  std::cerr << command << ": " << message << "\n";
  return status;
}

}  // namespace servotree::cli::sim_util
