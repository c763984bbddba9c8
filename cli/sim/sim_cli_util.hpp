// Helpers shared by the simulation subcommands (header-only: cli/ builds cli/sim/cmd_*.cpp).
#pragma once

#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace servotree::cli::sim_util {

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

/// A non-negative decimal seed; false when malformed.
inline bool parseSeed(const std::string& text, std::uint64_t& seed) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19) return false;
  seed = std::stoull(text);
  return true;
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

}  // namespace servotree::cli::sim_util
