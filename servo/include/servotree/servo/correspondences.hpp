// 3-D point correspondences between a demo view and a live view: demo foreground pixels with
// valid depth, carried into the live image by the demo -> live flow (sampled sub-pixel), both
// back-projected. The input of the rigid fit and of the point/colour-quality distances.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "servotree/servo/bilinear.hpp"
#include "servotree/servo/rgbd_geometry.hpp"

namespace servotree::servo {

struct CorrespondenceParams {
  DepthLimits depth;           // applied to demo and live depth
  std::size_t max_count = 0;   // keep at most this many (random subset), 0 = keep all
  std::uint64_t seed = 0;      // of the subset choice
  // Shrink the demo mask by this many pixels first: flow along an object's outline is pulled
  // towards the background's motion by the flow's smoothing, which biases the fit.
  int mask_erosion_px = 0;
};

// Column i of each matrix belongs to correspondence i.
struct Correspondences {
  Eigen::Matrix3Xd points_demo_cam;  // metres, demo camera frame
  Eigen::Matrix3Xd points_live_cam;  // metres, live camera frame
  Eigen::Matrix3Xf colour_demo;      // 0..255, R, G, B
  Eigen::Matrix3Xf colour_live;      // 0..255, bilinear at the flow target
  Eigen::Matrix2Xf pixels_demo;      // integer pixel positions
  Eigen::Matrix2Xf pixels_live;      // sub-pixel flow targets
  std::size_t mask_pixels = 0;       // demo foreground pixels considered
  std::size_t valid_before_thinning = 0;

  std::size_t size() const { return static_cast<std::size_t>(points_demo_cam.cols()); }
};

// For every pixel p with demo_mask(p) == 255 (and valid_flow(p) != 0 when valid_flow is given,
// e.g. a flowConsistencyMask): demo depth at p and live depth/colour at p + flow(p), bilinear.
// Pixels with invalid depth on either side, or whose target leaves the live image, are dropped.
// Throws std::invalid_argument for images of the wrong type or size.
Correspondences findCorrespondences(const RgbdView& demo, const cv::Mat& demo_mask, const RgbdView& live,
                                    const cv::Mat& flow_demo_to_live, const cv::Mat& valid_flow = cv::Mat(),
                                    const CorrespondenceParams& params = {});

}  // namespace servotree::servo
