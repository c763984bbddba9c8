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
  // Find the demo's object in the live image before the flow (object_locator.hpp): the live
  // image is shifted by the located offset when it exceeds locate_min_shift_px, the match's RMS
  // colour error is under locate_max_rms_error and under half of that at the demo's position.
  // Off by default: in whole shape-sorting episodes it let selection prefer demos whose object
  // lay far away and turned, which the servo then could not finish (docs/servo.md).
  bool locate_object = false;
  double locate_min_shift_px = 6.0;
  double locate_max_rms_error = 60.0;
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
// params.flow_in_region; first shifted by where locateObject finds the demo's object when
// params.locate_object and the object lies more than locate_min_shift_px away; with the
// forward-backward consistency mask when params.check_consistency (else `valid` is empty).
// `demo_gray` is the demo's flow input (its grey image, maybe with the background flattened).
struct DemoLiveFlow {
  cv::Mat flow;   // CV_32FC2, demo -> live in live image coordinates
  cv::Mat valid;  // CV_8UC1 consistency mask, or empty
  cv::Point2f located_shift_px{0, 0};  // the object location's shift applied first, or 0
};
DemoLiveFlow demoToLiveFlow(const DemoKeyframe& demo, const cv::Mat& demo_gray, const cv::Mat& live_rgb,
                            const cv::Mat& live_gray, OpticalFlow& flow, const MatchParams& params);

// Throws std::invalid_argument if the live observation's images do not match its intrinsics or
// the demo's image size.
FrameMatch matchFrame(const DemoKeyframe& demo, const Observation& live, OpticalFlow& flow,
                      const MatchParams& params = {});

}  // namespace servotree::servo
