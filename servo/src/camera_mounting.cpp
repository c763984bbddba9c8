#include "servotree/servo/camera_mounting.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace servotree::servo {

namespace {

cv::Mat fingers(const cv::Mat& depth, double max_depth_m) {
  cv::Mat near = (depth > 0.0f) & (depth < static_cast<float>(max_depth_m));
  return near;  // NaN compares false: no reading
}

}  // namespace

MountingCheck checkCameraMounting(const cv::Mat& demo_depth, const cv::Mat& live_depth, const MountingCheckParams& params) {
  if (demo_depth.type() != CV_32FC1 || live_depth.type() != CV_32FC1 || demo_depth.size() != live_depth.size())
    throw std::invalid_argument("camera mounting check: both depth images must be 32-bit float metres of one size");
  MountingCheck out;
  const cv::Mat a = fingers(demo_depth, params.max_finger_depth_m), b = fingers(live_depth, params.max_finger_depth_m);
  out.demo_pixels = static_cast<std::size_t>(cv::countNonZero(a));
  out.live_pixels = static_cast<std::size_t>(cv::countNonZero(b));
  if (out.demo_pixels < params.min_pixels || out.live_pixels < params.min_pixels) return out;
  out.compared = true;
  const int either = cv::countNonZero(a | b);
  out.iou = either > 0 ? static_cast<double>(cv::countNonZero(a & b)) / either : 0.0;
  // Demo finger pixels (shrunk by a pixel: the outline may round either way) where the live
  // camera reads something beyond the fingers' depth.
  cv::Mat inner;
  cv::erode(a, inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  const cv::Mat live_reads = (live_depth > 0.0f);
  const cv::Mat live_far = live_reads & ~b;
  const int with_reading = cv::countNonZero(inner & live_reads);
  out.uncovered_fraction = with_reading > 0 ? static_cast<double>(cv::countNonZero(inner & live_far)) / with_reading : 0.0;
  // Phase correlation of the smoothed silhouettes: the shift of the live fingers against the
  // demo's, to a fraction of a pixel.
  cv::Mat fa, fb;
  a.convertTo(fa, CV_64F, 1.0 / 255.0);
  b.convertTo(fb, CV_64F, 1.0 / 255.0);
  cv::GaussianBlur(fa, fa, cv::Size(), 1.5);
  cv::GaussianBlur(fb, fb, cv::Size(), 1.5);
  const cv::Point2d shift = cv::phaseCorrelate(fa, fb);
  out.shift_px = std::hypot(shift.x, shift.y);
  if (out.uncovered_fraction > params.max_uncovered_fraction) {
    std::ostringstream why;
    why.precision(3);
    why << "the gripper's fingers are not where the demonstrations saw them (" << 100.0 * out.uncovered_fraction
        << " % of where they were shows something farther, at most " << 100.0 * params.max_uncovered_fraction
        << " %; shifted by about "
        << out.shift_px << " px): the wrist camera is not mounted as when they were recorded; check its mounting and T_tcp_cam";
    out.problem = why.str();
  }
  return out;
}

}  // namespace servotree::servo
