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
#include "servotree/servo/object_locator.hpp"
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
  // When the check confirms less than this fraction of the demo's foreground, it is dropped for
  // this match: far from the keyframe (a block shifted by centimetres and turned by tens of
  // degrees) the backward flow disagrees almost everywhere, and the unchecked flow with RANSAC
  // and the colour check still brings the arm closer, where the check then holds again.
  double consistency_min_fraction = 0.2;
  // Find the demo's object in the live image (object_locator.hpp: shift and in-image turn)
  // and take the flow from the live image moved back by that, so the flow only follows what is
  // left. locate_object: always first, used when the match's RMS colour error is under
  // locate_max_rms_error and under half of that at the demo's position and the object moved
  // more than locate_min_shift_px or turned more than locate_min_turn_deg. Off by default: in
  // whole shape-sorting episodes it let selection prefer demos whose object lay far away and
  // turned (docs/servo.md). locate_when_lost (needs check_consistency): only when the plain
  // flow is lost (the check confirms less than consistency_min_fraction, or the object pixels it
  // carries land on colours further than lost_colour_error from theirs, RGB L2), and the located
  // flow is kept when it is not lost or lands on closer colours; the servo's default
  // (ServoParams).
  bool locate_object = false;
  bool locate_when_lost = false;
  double locate_min_shift_px = 6.0;
  double locate_min_turn_deg = 5.0;
  double locate_max_rms_error = 60.0;
  double lost_colour_error = 80.0;
  // The lost test above compares raw colours, so a block in a new colour or under a new light
  // is always "lost" and its flow replaced by a located one. With lost_test_invariant the
  // followed colours are compared after a per-channel affine colour map fitted on them
  // (fit_verification.hpp) and the texture must correlate: lost when the residual exceeds
  // lost_mapped_colour_error or the band-passed grey ZNCC is under lost_min_zncc. The table
  // where the block lay is still lost (its texture is not the block's); a recoloured block is not.
  bool lost_test_invariant = true;
  double lost_mapped_colour_error = 60.0;
  double lost_min_zncc = 0.2;
  LocatorParams locator;
  // Balance the live colours to the demo view's (colour_balance.hpp, grey world) before
  // matching, so that every colour comparison and the flow see the demo's light. Off by
  // default: it helps under a scene-wide light change and hurts under a new table colour
  // (docs/robustness.md).
  bool balance_colours = false;
};

struct FrameMatch {
  cv::Mat flow;        // demo -> live, CV_32FC2
  cv::Mat flow_valid;  // consistency mask, empty when not checked or dropped
  bool consistency_dropped = false;  // checked, but it confirmed too little (consistency_min_fraction)
  std::optional<ObjectLocation> located;  // the object location the flow started from, if any
  std::optional<double> followed_colour_error;  // followedColourError of this flow, when the match measured it
  std::optional<bool> followed_lost;            // the lost test's verdict on this flow, when the match made it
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
// params.flow_in_region; after locating the demo's object as params.locate_object /
// locate_when_lost say; with the forward-backward consistency mask when params.check_consistency
// (`valid` empty when not checked or when it confirmed less than consistency_min_fraction of the
// foreground: `consistency_dropped`). `demo_gray` is the demo's flow input (its grey image, maybe
// with the background flattened).
struct DemoLiveFlow {
  cv::Mat flow;   // CV_32FC2, demo -> live in live image coordinates
  cv::Mat valid;  // CV_8UC1 consistency mask, or empty
  bool consistency_dropped = false;
  std::optional<ObjectLocation> located;  // the object location applied first, if one was
  std::optional<double> followed_colour_error;  // followedColourError of this flow, when it was measured
  std::optional<bool> followed_lost;            // the lost test's verdict, when it was made
};

// The lost test (MatchParams::lost_test_invariant and its thresholds, or lost_colour_error) on
// a flow: `lost` and a badness to compare two flows by (lower is better).
struct FollowedVerdict {
  bool lost = false;
  double badness = 0.0;
  double raw_colour_error = 0.0;
};
FollowedVerdict followedVerdict(const DemoKeyframe& demo, const cv::Mat& live_rgb, const cv::Mat& flow, const cv::Mat& valid,
                                bool consistency_dropped, const MatchParams& params);
DemoLiveFlow demoToLiveFlow(const DemoKeyframe& demo, const cv::Mat& demo_gray, const cv::Mat& live_rgb,
                            const cv::Mat& live_gray, OpticalFlow& flow, const MatchParams& params);

// Mean RGB L2 distance (0..441) between the demo's object pixels (those `valid` confirms, when
// given) and the live pixels the demo -> live flow carries them to; infinite when none lands in
// the live image. Above MatchParams::lost_colour_error the flow counts as lost.
double followedColourError(const DemoKeyframe& demo, const cv::Mat& live_rgb, const cv::Mat& flow,
                           const cv::Mat& valid = cv::Mat());

// Throws std::invalid_argument if the live observation's images do not match its intrinsics or
// the demo's image size.
FrameMatch matchFrame(const DemoKeyframe& demo, const Observation& live, OpticalFlow& flow,
                      const MatchParams& params = {});

// matchFrame with the flow started from `start` (the demo's object placed there first, as a
// located flow is), whatever the plain flow would have found: for a location found by other
// means than matchFrame's own colour search (the object's shape, locateByShape).
FrameMatch matchFrameFrom(const DemoKeyframe& demo, const Observation& live, OpticalFlow& flow, const ObjectLocation& start,
                          const MatchParams& params = {});

// matchFrame with the flow on the shape of the scene instead of its appearance (geometryImage
// of the demo's and the live depth): the object's outline and steps in depth, whatever the
// light, colour or print. params' locating and lost test (which compare colours) are not used.
FrameMatch matchFrameByGeometry(const DemoKeyframe& demo, const Observation& live, OpticalFlow& flow,
                                const MatchParams& params = {});

}  // namespace servotree::servo
