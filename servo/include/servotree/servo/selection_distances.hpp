// The paper's demo-selection distances between a live view and a demo's first frame:
// point-quality (mean 3-D residual after the fit, outliers over 5 mm removed), colour-quality
// (mean RGB L2 over the same points) and reprojection (live warped into the demo view by the
// flow; mean RGB L2 over the demo's foreground). Lower is a better match.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "servotree/servo/demo_keyframe.hpp"
#include "servotree/servo/frame_match.hpp"
#include "servotree/servo/observation.hpp"

namespace servotree::servo {

// A distance, or +infinity with a note saying why it could not be computed.
struct DistanceValue {
  double value = std::numeric_limits<double>::infinity();
  std::size_t support = 0;  // points or pixels it averages over
  std::string note;         // why it is infinite
  bool finite() const { return value < std::numeric_limits<double>::infinity(); }
};

// D_PQ: the fit's transform applied to the demo points; pairs within outlier_m of their live
// point are kept; their mean distance (metres). Infinite without a fit or with nothing kept.
DistanceValue pointQualityDistance(const FrameMatch& match, double outlier_m = 0.005);

// D_CQ: mean RGB L2 (0..441) between demo and live colours over the pairs D_PQ keeps.
DistanceValue colourQualityDistance(const FrameMatch& match, double outlier_m = 0.005);

// D_RP: the live image warped into the demo view, I_L(x + u, y + v) (bilinear; black outside
// the live image), compared with the demo image by RGB L2 (0..441), averaged over the demo's
// foreground mask. `warped` receives the reprojection image when not null.
DistanceValue reprojectionDistance(const DemoKeyframe& demo, const Observation& live, const cv::Mat& flow_demo_to_live,
                                   cv::Mat* warped = nullptr);

}  // namespace servotree::servo
