#include "servotree/servo/flow_image.hpp"

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace servotree::servo {

namespace {

// (x - local mean) / local spread of a float image, as 8-bit grey 128 + 48 n.
cv::Mat locallyNormalised(const cv::Mat& x, double sigma_px, double floor) {
  cv::Mat mean, sq;
  cv::GaussianBlur(x, mean, cv::Size(), sigma_px);
  cv::GaussianBlur(x.mul(x), sq, cv::Size(), sigma_px);
  cv::Mat var = sq - mean.mul(mean), spread;
  cv::sqrt(cv::max(var, 0.0) + floor * floor, spread);
  cv::Mat out;
  cv::Mat((x - mean) / spread).convertTo(out, CV_8U, 48.0, 128.0);
  return out;
}

}  // namespace

cv::Mat geometryImage(const cv::Mat& depth_m) {
  if (depth_m.type() != CV_32FC1)
    throw std::invalid_argument("geometryImage: expected CV_32FC1 depth, got type " + std::to_string(depth_m.type()));
  // Missing readings take the mean of the valid ones around them (normalised convolution), so
  // a hole in the depth is not a step.
  cv::Mat valid = (depth_m > 0.0f) & (depth_m == depth_m), valid_f, mm;
  valid.convertTo(valid_f, CV_32F, 1.0 / 255.0);
  depth_m.convertTo(mm, CV_32F, 1000.0);
  mm.setTo(0.0f, valid == 0);
  cv::Mat sum, weight;
  cv::GaussianBlur(mm, sum, cv::Size(), 3.0);
  cv::GaussianBlur(valid_f, weight, cv::Size(), 3.0);
  cv::Mat filled = sum / cv::max(weight, 1e-6);
  filled.copyTo(mm, valid == 0);
  // A 1 mm floor on the spread: the sensor's noise on a flat surface stays mid-grey.
  return locallyNormalised(mm, 5.0, 1.0);
}

cv::Mat flowInputGray(const cv::Mat& rgb) {
  if (rgb.type() == CV_8UC1) return rgb;
  if (rgb.type() != CV_8UC3)
    throw std::invalid_argument("flowInputGray: expected an 8-bit RGB or grey image, got type " +
                                std::to_string(rgb.type()) + " with " +
                                std::to_string(rgb.channels()) + " channels");
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  // Local contrast normalisation: each pixel's grey level against the mean and spread of its
  // neighbourhood. A block in another colour, or under another light, shows its print with
  // another brightness and contrast; the flow's brightness constancy then holds again.
  cv::Mat g;
  gray.convertTo(g, CV_32F);
  return locallyNormalised(g, 5.0, 6.0);
}

cv::Mat flattenBackground(const cv::Mat& gray, const cv::Mat& mask, int margin_px) {
  if (gray.type() != CV_8UC1 || mask.type() != CV_8UC1 || gray.size() != mask.size())
    throw std::invalid_argument("flattenBackground: grey image and mask must be 8-bit 1-channel of the same size");
  if (margin_px < 0) throw std::invalid_argument("flattenBackground: margin_px must not be negative");
  cv::Mat keep = mask == 255;
  if (margin_px > 0) {
    const int k = 2 * margin_px + 1;
    cv::dilate(keep, keep, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
  }
  cv::Mat out = gray.clone();
  const cv::Scalar level = cv::countNonZero(mask == 255) > 0 ? cv::mean(gray, mask == 255) : cv::mean(gray);
  out.setTo(level, keep == 0);
  return out;
}

}  // namespace servotree::servo
