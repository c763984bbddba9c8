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
  // Local contrast normalisation: each pixel's grey level against the mean and spread of its
  // neighbourhood. A block in another colour, or under another light, shows its print with
  // another brightness and contrast; the flow's brightness constancy then holds again.
  cv::Mat g, mean, sq, var;
  gray.convertTo(g, CV_32F);
  constexpr double kSigma = 5.0, kFloor = 6.0;
  cv::GaussianBlur(g, mean, cv::Size(), kSigma);
  cv::GaussianBlur(g.mul(g), sq, cv::Size(), kSigma);
  var = sq - mean.mul(mean);
  cv::Mat spread;
  cv::sqrt(cv::max(var, 0.0) + kFloor * kFloor, spread);
  cv::Mat normalised = (g - mean) / spread;
  normalised.convertTo(gray, CV_8U, 48.0, 128.0);
  return gray;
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
