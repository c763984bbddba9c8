// Object candidates on a table from one RGB-D view: the depth back-projected to a point cloud in
// the robot base frame, the table plane found by RANSAC, and the points a little above it grouped
// into Euclidean clusters of block size. Used to search the table for a block the camera lost
// (the Recover task node, docs/recover.md); it sees only the view and knows nothing of the scene.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "servotree/servo/rgbd_geometry.hpp"

namespace servotree::servo {

struct TableClusterParams {
  // Depth readings outside [min_depth_m, max_depth_m] are ignored, as are 0 and NaN.
  double min_depth_m = 0.05;
  double max_depth_m = 2.0;
  // The cloud is thinned to one point per voxel of this size (base frame) before anything else,
  // so point counts measure surface area whatever the distance; 0 keeps every pixel.
  double voxel_m = 0.003;
  // RANSAC table plane: inlier distance, iterations, and how far its normal may lean from the
  // base z axis (the table is horizontal in the base frame).
  double plane_threshold_m = 0.005;
  int plane_max_iterations = 200;
  double max_plane_tilt_rad = 0.26;
  // The largest such plane is the table, if it holds at least this fraction of the cloud.
  double min_plane_fraction = 0.2;
  // Points between these heights above the plane are object candidates.
  double min_height_m = 0.01;
  double max_height_m = 0.08;
  // Euclidean clustering of those points.
  double cluster_tolerance_m = 0.01;
  std::size_t min_cluster_points = 30;
  // Clusters that cannot be a block: their highest point is higher than this above the table
  // (box walls reach the top of the height band), or their horizontal extent is larger.
  double max_cluster_height_m = 0.065;
  double max_cluster_size_m = 0.10;

  // Empty when usable, else a sentence naming the value that is wrong.
  std::string problem() const;
};

// One object candidate. Positions in the robot base frame, metres.
struct TableCluster {
  Eigen::Vector3d centroid_base = Eigen::Vector3d::Zero();  // mean of the cluster's points
  Eigen::Vector3d min_base = Eigen::Vector3d::Zero();       // axis-aligned bounds of its points
  Eigen::Vector3d max_base = Eigen::Vector3d::Zero();
  double height_m = 0.0;      // its highest point above the table plane
  std::size_t point_count = 0;  // points after the voxel grid
  // Mean R, G, B (0-255) of its pixels; none when the view has no colour image.
  std::optional<Eigen::Vector3d> mean_rgb;

  Eigen::Vector3d extent_m() const { return max_base - min_base; }
  // The larger of the x and y extents.
  double size_m() const { return std::max(max_base.x() - min_base.x(), max_base.y() - min_base.y()); }
};

// Everything one search saw, for diagnostics.
struct TableSegmentation {
  // The table plane n . p + d = 0 (base frame, n a unit normal pointing up): (n, d). None when no
  // horizontal plane large enough was found.
  std::optional<Eigen::Vector4d> plane_base;
  std::size_t cloud_points = 0;   // valid depth readings after the voxel grid
  std::size_t plane_points = 0;   // inliers of the table plane
  std::size_t band_points = 0;    // points in the height band above it
  std::vector<TableCluster> clusters;  // the kept ones, most points first
  std::size_t rejected_tall = 0;  // clusters dropped for their height
  std::size_t rejected_wide = 0;  // and for their horizontal extent
  std::string note;               // why there are no clusters, when that is not simply "none there"
};

// Segments the table seen in `view` with the camera at T_base_cam (T_base_tcp * T_tcp_cam).
// The geometry comes from the depth alone; the colour image, when there is one (view.rgb may be
// empty), gives the clusters' mean colour. Deterministic. Throws std::invalid_argument when the
// depth image is missing, not CV_32FC1 or not of the intrinsics' size, when a colour image is
// given that is not CV_8UC3 of that size, or when params.problem() is set.
TableSegmentation segmentTable(const RgbdView& view, const Eigen::Isometry3d& T_base_cam,
                               const TableClusterParams& params = {});

// segmentTable(...).clusters.
std::vector<TableCluster> findTableClusters(const RgbdView& view, const Eigen::Isometry3d& T_base_cam,
                                            const TableClusterParams& params = {});

}  // namespace servotree::servo
