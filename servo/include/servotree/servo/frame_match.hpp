// Registration of a live observation against a demo frame: demo -> live flow, correspondences
// on the demo's foreground, and the RANSAC fit of the demo-to-live motion in the TCP frame. The
// shared first half of servoing and of the selection distances.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "servotree/servo/correspondences.hpp"
#include "servotree/servo/demo_keyframe.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/flow_consistency.hpp"
#include "servotree/servo/observation.hpp"
#include "servotree/servo/ransac_fit.hpp"

namespace servotree::servo {

struct MatchParams {
  CorrespondenceParams correspondences;
  RansacParams ransac;                 // ransac.dof picks 6-DoF or gripper-down 4-DoF
  bool check_consistency = false;      // forward-backward check (a second flow computation)
  // >= 0: flow from the demo image with its background flattened beyond this margin (pixels)
  // around the foreground mask (flattenBackground); < 0: the demo image as recorded.
  int flatten_background_px = -1;
  // Flow effort on the bounding box of the demo's foreground (OpticalFlow::computeInRegion),
  // the only place correspondences come from; false: the whole image at full effort.
  bool flow_in_region = true;
  FlowConsistencyParams consistency;
};

struct FrameMatch {
  cv::Mat flow;        // demo -> live, CV_32FC2
  cv::Mat flow_valid;  // consistency mask, empty when not checked
  Correspondences correspondences;      // camera-frame points and colours
  Eigen::Matrix3Xd points_demo_tcp;     // the same points in the demo TCP frame
  Eigen::Matrix3Xd points_live_tcp;     // and in the live TCP frame
  // fit->T_dst_src maps demo-TCP-frame points to live-TCP-frame points: it is the correction
  // A = T_tcp_cam * T_livecam_democam * T_tcp_cam^-1, and the TCP pose that reproduces the
  // demo view is T_base_tcp * A.
  FitResult fit;
};

// Mean RGB L2 distance (0..441) between demo and live colours over the fit's inliers; nullopt
// without a fit.
std::optional<double> meanInlierColourError(const FrameMatch& match);

// The demo -> live flow as matchFrame computes it: in region mode around the demo's mask when
// params.flow_in_region.
cv::Mat demoToLiveFlow(const cv::Mat& demo_gray, const cv::Mat& demo_mask, const cv::Mat& live_gray,
                       OpticalFlow& flow, const MatchParams& params);

// Throws std::invalid_argument if the live observation's images do not match its intrinsics or
// the demo's image size.
FrameMatch matchFrame(const DemoKeyframe& demo, const Observation& live, OpticalFlow& flow,
                      const MatchParams& params = {});

}  // namespace servotree::servo
