// Is a fit's target the demo's object? Two tests that a change of the light or of the object's
// colour leaves alone, for the servo's fit check and the selection distance:
//
// - appearance after an affine colour map: live = G * demo + o per channel (gain, offset),
//   fitted on the fit's inliers by least squares. A block in a new colour, or under a new light,
//   is the demo's colours consistently shifted: the map absorbs the shift and what is left
//   (the residual) is small, and the block's printed texture still correlates: the zero-mean
//   normalised cross-correlation (ZNCC) of the band-passed grey images, demo against live
//   warped by the flow. Band-passing removes the shading of whole faces (a light from
//   elsewhere brightens another side) and keeps the texture; ZNCC ignores its contrast. Another
//   textured surface (the table where the block lay, another block's print) correlates little.
//   Neither test alone tells a uniform surface from the block: a map takes any colours onto a
//   nearly uniform table, and the flow bends to make prints alike; the shape is the firm test.
// - shape from depth: the demo's object and a ring of its surroundings, moved by the fit into the
//   live camera and compared with the live depth there. The right object agrees inside (its
//   surface) and outside (the table around it, at the object's foot). The bare table where the
//   block lay agrees inside (a plane onto a plane, the fit moved down by the block's height) and
//   not outside (the ring lands a block's height below the table); another shape of the same
//   colour leaves parts of the mask over the table and parts of itself in the ring.
#pragma once

#include <algorithm>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "servotree/servo/demo_keyframe.hpp"
#include "servotree/servo/frame_match.hpp"
#include "servotree/servo/observation.hpp"

namespace servotree::servo {

struct ColourMapResult {
  Eigen::Vector3d gain = Eigen::Vector3d::Ones();    // per channel, live = gain * demo + offset
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  double raw_error = 0.0;       // mean RGB L2 before the map (meanInlierColourError)
  double mapped_error = 0.0;    // mean RGB L2 of the residual after the map
  std::size_t support = 0;      // inliers used
};

struct ColourMapParams {
  // A channel whose demo colours vary less than this (standard deviation, 0..255) cannot
  // determine a gain: its gain is taken as the ratio of the means (offset 0) instead.
  double min_channel_std = 2.0;
  // Gains are clamped to [1 / max_gain, max_gain] (a 180 degree hue turn of a saturated block
  // moves a channel from 30 to 200: 6.7); a negative gain (an inverted texture) is not a colour change.
  double max_gain = 10.0;
};

// The map fitted on colour pairs (column i of both, 0..255); nullopt with fewer than 8 pairs.
std::optional<ColourMapResult> fitColourMap(const Eigen::Matrix3Xf& demo, const Eigen::Matrix3Xf& live,
                                            const ColourMapParams& params = {});

// Fits the map on the fit's inliers (all correspondences when `use_inliers` is false or there is
// no fit); nullopt with fewer than 8 pairs.
std::optional<ColourMapResult> fitColourMap(const FrameMatch& match, bool use_inliers = true,
                                            const ColourMapParams& params = {});

struct TextureParams {
  // Band-pass: grey blurred by sigma_fine_px minus grey blurred by sigma_coarse_px.
  double sigma_fine_px = 1.0;
  double sigma_coarse_px = 4.0;
  int erosion_px = 2;  // the compared pixels stay this far inside the mask (the outline is not texture)
};

// ZNCC (-1..1) of the band-passed demo grey and live grey warped into the demo view by
// `flow_demo_to_live`, over the demo pixels `where` (CV_8UC1, 255) eroded by erosion_px that the
// flow carries into the live image. nullopt with fewer than 16 pixels or when either side is flat.
std::optional<double> textureCorrelation(const cv::Mat& demo_rgb, const cv::Mat& live_rgb, const cv::Mat& flow_demo_to_live,
                                         const cv::Mat& where, const TextureParams& params = {});

// The demo pixels of the fit's inliers (CV_8UC1, 255), dilated by one pixel so that erosion
// keeps the inside of a sampled set; empty without a fit.
cv::Mat inlierPixelMask(const FrameMatch& match, cv::Size size);

struct ShapeParams {
  // The ring: demo pixels between ring_inner_px and ring_outer_px outside the mask (the inner gap
  // leaves the flow's and the fit's blur at the outline alone); the mask itself is eroded by
  // ring_inner_px too.
  int ring_inner_px = 2;
  int ring_outer_px = 7;
  // A moved demo point agrees with the live depth within max(tolerance_m, tolerance_rel * depth).
  double tolerance_m = 0.004;
  double tolerance_rel = 0.01;
  // Ring pixels nearer the demo camera than the object's nearest point minus this are in front of
  // it (the fingers at a pre-grasp keyframe): not part of the object's surroundings, skipped.
  double in_front_margin_m = 0.01;
  // A ring pixel also agrees when, in the demo and in the live view alike, the surroundings lie
  // at least this far below the moved object's top (its nearest point to the live camera): the
  // object's outline is where the demo's was, whatever it stands on. In a tower a block stands on
  // another block, at another height than its demo's, so its surroundings lie elsewhere than the
  // demo's; a surface that continues past the outline (the fit on a bigger object) lies within a
  // block's top of the nearest point and still disagrees. 0 turns it off.
  double surroundings_drop_m = 0.02;
  int stride_px = 1;  // every stride-th pixel in u and v
  int window_px = 1;  // a moved point agrees with the nearest live depth within this many pixels
};

struct ShapeAgreement {
  double inside = 0.0;          // fraction of eroded-mask pixels whose moved point agrees
  double ring = 0.0;            // the same over the ring
  std::size_t inside_support = 0, ring_support = 0;  // pixels compared (moved into the live image with depth)
  // Of those, the disagreeing ones: the live depth nearer the camera than the moved point
  // (something else in front of it), or farther (nothing where the object should be).
  std::size_t inside_closer = 0, inside_farther = 0, ring_closer = 0, ring_farther = 0;
  // The smaller of the two: the shape check's figure (1 = the object and its surroundings as in the demo).
  double score() const { return std::min(inside, ring); }
};

// The demo's mask and ring moved by `fit_T_live_demo_tcp` (FrameMatch::fit->T_dst_src) into the
// live view. nullopt when either part has no pixel to compare.
std::optional<ShapeAgreement> shapeAgreement(const DemoKeyframe& demo, const Observation& live,
                                             const Eigen::Isometry3d& fit_T_live_demo_tcp, const ShapeParams& params = {});

// The verdict of both tests on a match, with the figures for a report.
struct FitVerificationParams {
  ColourMapParams colour_map;
  TextureParams texture;
  ShapeParams shape;
  // Appearance: refused when the residual after the colour map exceeds max_mapped_colour_error
  // (RGB L2) or the texture over the inliers does not correlate (ZNCC under min_zncc). 0 / -1
  // disable each.
  // The residual is texture the map cannot explain; on the right block seen from afar (the flow
  // a pixel or two off its print) it measured 25-45 on development scenes, so 60 only refuses
  // colours that have nothing to do with the demo's.
  double max_mapped_colour_error = 60.0;
  // The right block measured ZNCC 0.1-0.6 under a new light or colour seen from afar
  // (development scenes), a block's demo on the table around 0 (but up to 0.4: the flow bends to
  // make prints alike; comparing through the rigid fit instead refused right blocks, whose
  // fit from afar is not precise to the print's few pixels).
  double min_zncc = 0.1;
  // Shape: refused when min(inside, ring) agreement is under this. 0 disables it. The bare
  // table where the block lay scores about 0 (its ring), the right block 0.7-1.0 even a few
  // millimetres off (development scenes: the pre-grasp hover under a new light and colour),
  // so this test refuses what is clearly not the object; telling similar shapes apart (a
  // square demo on a round block, 0.76-0.85) is the selection's shape term's job.
  double min_shape_agreement = 0.5;
};

struct FitVerification {
  std::optional<ColourMapResult> colour;
  std::optional<double> zncc;
  std::optional<ShapeAgreement> shape;
  std::string problem;  // empty: accepted; else why the fit is not of the demo's object
  bool accepted() const { return problem.empty(); }
};

FitVerification verifyFit(const DemoKeyframe& demo, const Observation& live, const FrameMatch& match,
                          const FitVerificationParams& params = {});

}  // namespace servotree::servo
