// Forward-backward consistency of dense optical flow: marks demo pixels whose flow is unreliable
// (occluded in the live image, leaving it, or inconsistent), so correspondences can skip them.
#pragma once

#include <opencv2/core.hpp>

namespace servotree::servo {

struct FlowConsistencyParams {
  // A pixel p is consistent when |F(p) + B(p + F(p))| <= max_error_px + relative * (|F(p)| + |B|),
  // B sampled bilinearly; the relative term admits the larger error of long flow vectors.
  double max_error_px = 1.0;
  double relative = 0.05;
};

// Mask (CV_8UC1, 255 = consistent) over the forward flow's pixels. `forward` is demo -> live,
// `backward` live -> demo, both CV_32FC2 of the same size. Pixels whose target falls outside the
// live image are 0. Throws std::invalid_argument for wrong types or sizes.
cv::Mat flowConsistencyMask(const cv::Mat& forward, const cv::Mat& backward,
                            const FlowConsistencyParams& params = {});

}  // namespace servotree::servo
