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
#include "servotree/servo/fit_verification.hpp"
#include "servotree/servo/footprint.hpp"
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

// D_RB, the robust distance: what a new light or new object colours leave alone.
//   D_RB = w_raw * min(D_RP, raw_cap) + w_mapped * mapped + w_texture * (1 - max(zncc, 0))
//          + w_shape * (1 - shape)
// `mapped`: D_RP after a per-channel affine colour map (fitColourMap) between the demo's
// foreground and the live image warped into the demo view, so a consistently shifted colour
// costs nothing; `zncc`: the band-passed texture's correlation over the foreground
// (textureCorrelation; 0 when there is no texture to compare); `shape`: shapeAgreement of the
// fit (the object's surface and its surroundings in depth), which tells same-coloured blocks of
// other shapes and the bare table from the demo's block. Infinite without a fit.
struct RobustDistanceParams {
  ColourMapParams colour_map;
  TextureParams texture;
  ShapeParams shape;
  // Weights measured on development scenes (300-311): the colour residual after the map is
  // small on the bare table (6-10: a uniform surface maps onto anything) and 25-70 on a
  // recoloured block seen from afar, so it counts for little; the shape agreement of a square
  // demo on a round block is 0.8-0.85 at the home pose (1.0 on its own block), hence its weight.
  // Raw colour still tells blocks apart when the light and colours are the demo's (the right
  // block 10-50, another block 110-190 on the nominal scene), so it counts up to a cap: past it
  // (every candidate under a recolour, 100-190) it says nothing and cannot mislead.
  double w_raw = 0.5;
  double raw_cap = 120.0;
  double w_mapped = 0.5;
  double w_texture = 50.0;
  double w_shape = 250.0;
  // The footprint term: w_footprint * (1 - similarity) of the demo's object footprint against
  // the live object the fit puts it on (footprint.hpp). Infinite when no object stands within
  // footprint_near_m of where the fit puts the demo's object (the bare table where a block lay)
  // or the object there would not pass where the demo's went (fitsWhereTheDemosWent: a
  // distractor too wide for every hole). On development
  // scenes with every block in one colour a block's demo scored 0.88-0.95 on its own block,
  // 0.25-0.57 on the square or the disc of nearly its size and under 0.05 on the others.
  FootprintParams footprint;
  double w_footprint = 500.0;
  double footprint_near_m = 0.03;
  // Selection looks for the demo's object by shape (locateByShape, similarity at least
  // relocate_min_similarity) when the fit put it on a footprint less similar than
  // relocate_below_similarity, and keeps that match when it scores better. 0 disables it. The
  // floor is low: a match on an object of another shape pays its footprint term, so it wins only
  // when no demo finds a better one (a block no demonstration showed).
  double relocate_below_similarity = 0.75;
  double relocate_min_similarity = 0.1;
  double relocate_min_gain = 0.2;  // the object found must be this much more similar than where the fit landed
};
struct RobustDistance {
  DistanceValue value;
  std::optional<ColourMapResult> colour;  // over the foreground, demo against the reprojection (raw_error: D_RP)
  std::optional<double> zncc;
  std::optional<ShapeAgreement> shape;
  std::optional<double> footprint_similarity;  // when the live objects were given and the demo has a footprint
  std::optional<Footprint> live_footprint;  // the live object compared with, when there was one
  bool relocated = false;  // the flow started from where the demo's object's shape was found (selection)
  std::string summary() const;  // "raw 80.2, mapped 12.3, zncc 0.61, shape 0.93/0.88, footprint 0.91"
};
// `live_objects` (liveObjects of the live view, computed once per selection): the objects the
// footprint term compares with; null or empty (no table plane found, nothing on it) leaves the
// term out.
RobustDistance robustDistance(const DemoKeyframe& demo, const Observation& live, const FrameMatch& match,
                              const RobustDistanceParams& params = {}, const std::vector<LiveObject>* live_objects = nullptr);

}  // namespace servotree::servo
