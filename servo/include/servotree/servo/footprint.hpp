// An object's footprint on the table, from depth alone: the part of it that stands at least a
// centimetre above the table, seen from straight above, as a filled silhouette on a metric grid.
// Light and colour do not change it, and it tells a square block from a round or a triangular
// one of the same colour, an unseen hexagon from all three, and a block from the bare table
// where it lay (no footprint there). Two footprints are compared by their overlap (IoU) at the
// best in-plane turn, centroids on top of each other.
//
// The demo's object comes from its foreground mask (its pixels back-projected with the demo's
// depth, the table height read from a ring of pixels around the mask); the live objects from
// segmentTable's clusters, each filled with the live pixels of its height band. Both in the
// robot base frame, whose z axis is the table's normal.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "servotree/servo/demo_keyframe.hpp"
#include "servotree/servo/object_locator.hpp"
#include "servotree/servo/observation.hpp"
#include "servotree/servo/table_clusters.hpp"

namespace servotree::servo {

struct FootprintParams {
  // The grid: cells of cell_m, grid_cells wide and high, the silhouette's centroid in the middle
  // (2 mm x 64 = 12.8 cm holds every block and most distractors).
  double cell_m = 0.002;
  int grid_cells = 64;
  // Only what stands this far above the table is the object's (the table's own noise and the
  // mask's outline bleeding onto the table stay out), as segmentTable's height band does.
  double min_height_m = 0.01;
  double max_height_m = 0.08;
  // The demo's table height: the median height of the demo pixels between these distances
  // outside its mask.
  int table_ring_inner_px = 3;
  int table_ring_outer_px = 10;
  // Fewer object points than this give no footprint (a sliver at the image edge).
  std::size_t min_points = 30;
  // The turn search of compareFootprints, and the area ratio beyond which two footprints are
  // not compared (their IoU cannot reach 1 / max_area_ratio).
  double turn_step_deg = 4.0;
  double max_area_ratio = 1.8;
  // Turns whose IoU is within this of the best are about as good (a square fits at four; the
  // grid makes their IoUs differ by a few hundredths); the texture chooses among them.
  double equivalent_turn_iou = 0.1;
  // The print decides between such turns when its correlation reaches min_texture_zncc and beats
  // the next turn's by min_texture_margin (a square's print measured 0.5 at its own turn, 0.3-0.4
  // at the others, on development scenes; a disc's checker under another light 0.1 everywhere).
  double min_texture_zncc = 0.2;
  double min_texture_margin = 0.1;
  // A live object is too large for a demo's (fitsWhereTheDemosWent is false) when its area is
  // more than larger_area_ratio times the demo object's or its extent more than larger_extent_m
  // beyond it: it would not pass where the demo's object went (a 54 mm disc through a 44 mm
  // disc's hole, a square through a triangle's). The same block measures within 10 % and 2 mm.
  double larger_area_ratio = 1.3;
  double larger_extent_m = 0.005;
};

struct Footprint {
  // CV_8UC1 grid_cells x grid_cells, 255 inside; column = base x, row = base y, the centroid at
  // the grid's centre.
  cv::Mat silhouette;
  Eigen::Vector3d centre_base = Eigen::Vector3d::Zero();  // the centroid (x, y) and the object points' mean z
  double area_m2 = 0.0;
  double extent_m = 0.0;   // the largest distance across the outline
  std::size_t points = 0;  // object points it was made from
};

// The footprint of base-frame points (already cut to the height band); nullopt with fewer than
// params.min_points.
std::optional<Footprint> footprintOfPoints(const std::vector<Eigen::Vector3d>& points_base, const FootprintParams& params = {});

// The footprint of the demo's foreground object; nullopt when the mask, the depth or the table
// around it gives too few points.
std::optional<Footprint> demoFootprint(const DemoKeyframe& demo, const FootprintParams& params = {});

// An object on the live table: segmentTable's cluster and its footprint.
struct LiveObject {
  TableCluster cluster;
  Footprint footprint;
};

// Every block-sized object on the live table with its footprint (segmentTable on the live view,
// then each cluster filled with the live pixels of the height band inside its bounds). Empty when
// no table plane is found. Throws what segmentTable throws.
std::vector<LiveObject> liveObjects(const Observation& live, const FootprintParams& params = {},
                                    const TableClusterParams& table = {});

struct FootprintMatch {
  double iou = 0.0;       // 0..1, at the best turn
  double turn_rad = 0.0;  // demo -> live turn about the base z axis at that IoU
  std::vector<double> equivalent_turns_rad;  // every turn about as good (FootprintParams::equivalent_turn_iou), best first
  // At that turn, how far the outlines lie apart where they differ most: the mean of the largest
  // fifth of every outline point's distance to the other outline (both ways). Overlap alone barely tells
  // a 40 mm square from a 44 mm disc (IoU 0.84 at best); their outlines differ by up to 6 mm at
  // the corners. Infinite when not compared.
  double outline_deviation_m = std::numeric_limits<double>::infinity();
  // 0..1, 1 the same outline: IoU discounted by the deviation beyond the grid's rounding
  // (exp(-(deviation - 2 mm) / 2 mm)).
  double similarity() const;
};

// The demo footprint turned over the whole circle onto the live one (centroids aligned); the best
// IoU and its turn. IoU 0 when the areas differ by more than params.max_area_ratio.
FootprintMatch compareFootprints(const Footprint& demo, const Footprint& live, const FootprintParams& params = {});

// False when `live` is too large to pass where `demo` went (FootprintParams::larger_area_ratio,
// larger_extent_m); a smaller object of another shape passes.
bool fitsWhereTheDemosWent(const Footprint& live, const Footprint& demo, const FootprintParams& params = {});

// The live object whose footprint centre lies nearest `point_base` (x, y), if within max_distance_m.
const LiveObject* liveObjectNear(const std::vector<LiveObject>& objects, const Eigen::Vector3d& point_base,
                                 double max_distance_m);

// The demo's object's centre moved by a fit (FrameMatch::fit->T_dst_src, demo TCP -> live TCP
// frame) into the live base frame: where the fit says the demo's object is now.
Eigen::Vector3d fittedObjectCentre(const DemoKeyframe& demo, const Observation& live, const Footprint& demo_footprint,
                                   const Eigen::Isometry3d& fit_T_live_demo_tcp);

// Where the demo's object is in the live image by shape: the live object whose footprint
// matches the demo's best (FootprintMatch::similarity at least min_similarity) of those that fit
// where the demo's went, as a demo-pixel -> live-pixel affine map (the
// demo's object pixels moved on the table by the footprints' turn and shift, then projected into
// the live camera; least squares). Of equally good turns (a symmetric block), the one whose
// printed texture correlates best (band-passed grey ZNCC) when it does so clearly
// (FootprintParams::min_texture_zncc, min_texture_margin), else the one nearest
// preferred_turn_rad. `rms_colour_error` of the result is
// 0: colour played no part.
struct ShapeLocation {
  ObjectLocation location;
  FootprintMatch match;
  const LiveObject* object = nullptr;
};
std::optional<ShapeLocation> locateByShape(const DemoKeyframe& demo, const Footprint& demo_footprint,
                                           const std::vector<LiveObject>& objects, const Observation& live, double min_similarity,
                                           const FootprintParams& params = {}, double preferred_turn_rad = 0.0);

}  // namespace servotree::servo
