#include "servotree/servo/object_locator.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace servotree::servo {

std::optional<ObjectLocation> locateObject(const cv::Mat& demo_rgb, const cv::Mat& demo_mask, const cv::Mat& live_rgb) {
  const int pixels = cv::countNonZero(demo_mask);
  if (pixels == 0 || 2 * pixels > demo_mask.rows * demo_mask.cols) return std::nullopt;
  const cv::Rect box = cv::boundingRect(demo_mask);
  if (box.width >= live_rgb.cols || box.height >= live_rgb.rows) return std::nullopt;
  cv::Mat mask3;
  cv::cvtColor(demo_mask(box), mask3, cv::COLOR_GRAY2RGB);
  cv::Mat score;
  // Squared differences over the mask only: the background the demo saw around the object
  // says nothing about where the object is now.
  cv::matchTemplate(live_rgb, demo_rgb(box), score, cv::TM_SQDIFF, mask3);
  double best = 0.0;
  cv::Point at;
  cv::minMaxLoc(score, &best, nullptr, &at, nullptr);
  ObjectLocation location;
  location.offset_px = cv::Point2f(static_cast<float>(at.x - box.x), static_cast<float>(at.y - box.y));
  const auto rms = [&](double sum) { return std::sqrt(std::max(0.0, sum) / (3.0 * pixels)); };
  location.rms_colour_error = rms(best);
  location.rms_at_demo_position = rms(score.at<float>(box.y, box.x));
  return location;
}

}  // namespace servotree::servo
