#include "servotree/servo/rgbd_geometry.hpp"

#include <stdexcept>

namespace servotree::servo {

void checkRgbdView(const RgbdView& view, const std::string& what) {
  const std::string problem = view.intrinsics.problem();
  if (!problem.empty()) throw std::invalid_argument(what + ": camera " + problem);
  const auto size = [](const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); };
  const std::string expected = std::to_string(view.intrinsics.width) + "x" + std::to_string(view.intrinsics.height);
  if (view.rgb.type() != CV_8UC3) throw std::invalid_argument(what + ": rgb image must be 8-bit 3-channel");
  if (view.depth_m.type() != CV_32FC1)
    throw std::invalid_argument(what + ": depth image must be 32-bit float metres");
  if (view.rgb.cols != view.intrinsics.width || view.rgb.rows != view.intrinsics.height)
    throw std::invalid_argument(what + ": rgb image is " + size(view.rgb) + ", expected " + expected);
  if (view.depth_m.cols != view.intrinsics.width || view.depth_m.rows != view.intrinsics.height)
    throw std::invalid_argument(what + ": depth image is " + size(view.depth_m) + ", expected " + expected);
}

}  // namespace servotree::servo
