#include "servotree/servo/flow_image.hpp"

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace servotree::servo {

cv::Mat flowInputGray(const cv::Mat& rgb) {
  if (rgb.type() == CV_8UC1) return rgb;
  if (rgb.type() != CV_8UC3)
    throw std::invalid_argument("flowInputGray: expected an 8-bit RGB or grey image, got type " +
                                std::to_string(rgb.type()) + " with " +
                                std::to_string(rgb.channels()) + " channels");
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  return gray;
}

}  // namespace servotree::servo
