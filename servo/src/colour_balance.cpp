#include "servotree/servo/colour_balance.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace servotree::servo {

cv::Vec3d greyWorldGains(const cv::Mat& live_rgb, const cv::Mat& demo_rgb) {
  if (live_rgb.type() != CV_8UC3 || demo_rgb.type() != CV_8UC3)
    throw std::invalid_argument("colour balance: the live and demo images must be 8-bit RGB");
  if (live_rgb.size() != demo_rgb.size())
    throw std::invalid_argument("colour balance: the live image is " + std::to_string(live_rgb.cols) + "x" +
                                std::to_string(live_rgb.rows) + " but the demo image is " +
                                std::to_string(demo_rgb.cols) + "x" + std::to_string(demo_rgb.rows));
  const cv::Scalar live_mean = cv::mean(live_rgb), demo_mean = cv::mean(demo_rgb);
  cv::Vec3d gains;
  for (int c = 0; c < 3; ++c) {
    // An all-black live channel has no colour to scale: leave it (gain 1) rather than divide by 0.
    const double gain = live_mean[c] > 0.0 ? demo_mean[c] / live_mean[c] : 1.0;
    gains[c] = std::clamp(gain, 0.25, 4.0);
  }
  return gains;
}

Observation balancedTo(const Observation& live, const cv::Mat& demo_rgb) {
  const cv::Vec3d g = greyWorldGains(live.rgb, demo_rgb);
  Observation balanced = live;
  balanced.rgb = cv::Mat();  // the copy shares live's pixels: give it its own, so live stays as it is
  cv::multiply(live.rgb, cv::Scalar(g[0], g[1], g[2]), balanced.rgb, 1.0, CV_8UC3);
  return balanced;
}

bool parseColourBalance(const std::string& text) {
  if (text == "off") return false;
  if (text == "grey_world") return true;
  throw std::invalid_argument("--colour-balance '" + text + "': expected off or grey_world");
}

}  // namespace servotree::servo
