// Bilinear sampling of depth, colour and flow images at sub-pixel positions, so flow targets
// are used as they are instead of being rounded to whole pixels.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace servotree::servo {

// Which depth readings count: zero, NaN, infinite and readings outside [min_m, max_m] are
// dropped. A bilinear sample whose four neighbours differ by more than max_spread_m straddles a
// depth edge (object against table) and is dropped instead of blended into a point in mid-air.
struct DepthLimits {
  double min_m = 0.02;
  double max_m = 5.0;
  double max_spread_m = 0.01;

  bool valid(double depth_m) const { return depth_m >= min_m && depth_m <= max_m; }  // false for NaN
};

// True when (u, v) lies where all four bilinear neighbours exist: 0 <= u <= cols-1, same for v.
bool insideForBilinear(const cv::Mat& image, double u, double v);

// Depth (CV_32FC1, metres) at (u, v); nullopt outside the image, when a neighbour with non-zero
// weight is not valid, or across a depth edge.
std::optional<double> sampleDepthBilinear(const cv::Mat& depth_m, double u, double v,
                                          const DepthLimits& limits = {});

// Colour (CV_8UC3) at (u, v) as three floats 0..255 in the image's channel order; nullopt
// outside the image.
std::optional<Eigen::Vector3f> sampleColourBilinear(const cv::Mat& rgb, double u, double v);

// Flow vector (CV_32FC2) at (u, v); nullopt outside the image.
std::optional<Eigen::Vector2f> sampleFlowBilinear(const cv::Mat& flow, double u, double v);

}  // namespace servotree::servo
