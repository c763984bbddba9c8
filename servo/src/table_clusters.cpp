#include "servotree/servo/table_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

// PCL stays in this file: its headers are heavy to compile and not part of servo's API.
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace servotree::servo {

namespace {

using Point = pcl::PointXYZRGB;
using Cloud = pcl::PointCloud<Point>;

std::string num(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

Cloud::Ptr cloudInBase(const RgbdView& view, const Eigen::Isometry3d& T_base_cam, const TableClusterParams& params,
                       bool has_colour) {
  Cloud::Ptr cloud(new Cloud);
  cloud->reserve(static_cast<std::size_t>(view.depth_m.total()));
  for (int v = 0; v < view.depth_m.rows; ++v) {
    const float* row = view.depth_m.ptr<float>(v);
    const cv::Vec3b* colour = has_colour ? view.rgb.ptr<cv::Vec3b>(v) : nullptr;
    for (int u = 0; u < view.depth_m.cols; ++u) {
      const double d = row[u];
      if (!(d >= params.min_depth_m && d <= params.max_depth_m)) continue;  // also 0 and NaN
      const Eigen::Vector3d p = T_base_cam * backProject(view.intrinsics, u, v, d);
      Point q;
      q.x = static_cast<float>(p.x());
      q.y = static_cast<float>(p.y());
      q.z = static_cast<float>(p.z());
      if (colour) {
        q.r = colour[u][0];
        q.g = colour[u][1];
        q.b = colour[u][2];
      }
      cloud->push_back(q);
    }
  }
  if (params.voxel_m <= 0.0 || cloud->empty()) return cloud;
  Cloud::Ptr thinned(new Cloud);
  pcl::VoxelGrid<Point> grid;  // averages the colour too
  grid.setInputCloud(cloud);
  const float leaf = static_cast<float>(params.voxel_m);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*thinned);
  return thinned;
}

}  // namespace

std::string TableClusterParams::problem() const {
  const auto bad = [](const char* name, double value, const char* expected) {
    return std::string(name) + " = " + num(value) + ": expected " + expected;
  };
  if (!(min_depth_m >= 0.0)) return bad("min_depth_m", min_depth_m, ">= 0");
  if (!(max_depth_m > min_depth_m)) return bad("max_depth_m", max_depth_m, "> min_depth_m");
  if (!(voxel_m >= 0.0) || !std::isfinite(voxel_m)) return bad("voxel_m", voxel_m, ">= 0");
  if (!(plane_threshold_m > 0.0)) return bad("plane_threshold_m", plane_threshold_m, "> 0");
  if (plane_max_iterations < 1) return bad("plane_max_iterations", plane_max_iterations, ">= 1");
  if (!(max_plane_tilt_rad >= 0.0 && max_plane_tilt_rad < M_PI / 2))
    return bad("max_plane_tilt_rad", max_plane_tilt_rad, "in [0, pi/2)");
  if (!(min_plane_fraction > 0.0 && min_plane_fraction <= 1.0))
    return bad("min_plane_fraction", min_plane_fraction, "in (0, 1]");
  if (!(min_height_m >= 0.0)) return bad("min_height_m", min_height_m, ">= 0");
  if (!(max_height_m > min_height_m)) return bad("max_height_m", max_height_m, "> min_height_m");
  if (!(cluster_tolerance_m > 0.0)) return bad("cluster_tolerance_m", cluster_tolerance_m, "> 0");
  if (min_cluster_points < 1) return bad("min_cluster_points", 0.0, ">= 1");
  if (!(max_cluster_height_m > 0.0)) return bad("max_cluster_height_m", max_cluster_height_m, "> 0");
  if (!(max_cluster_size_m > 0.0)) return bad("max_cluster_size_m", max_cluster_size_m, "> 0");
  return {};
}

TableSegmentation segmentTable(const RgbdView& view, const Eigen::Isometry3d& T_base_cam,
                               const TableClusterParams& params) {
  const std::string what = "table clusters";
  if (const std::string p = params.problem(); !p.empty()) throw std::invalid_argument(what + ": " + p);
  if (const std::string p = view.intrinsics.problem(); !p.empty()) throw std::invalid_argument(what + ": camera " + p);
  if (view.depth_m.type() != CV_32FC1) throw std::invalid_argument(what + ": depth image must be 32-bit float metres");
  if (view.depth_m.cols != view.intrinsics.width || view.depth_m.rows != view.intrinsics.height)
    throw std::invalid_argument(what + ": depth image is " + std::to_string(view.depth_m.cols) + "x" +
                                std::to_string(view.depth_m.rows) + ", expected " + std::to_string(view.intrinsics.width) +
                                "x" + std::to_string(view.intrinsics.height));
  const bool has_colour = !view.rgb.empty();
  if (has_colour && (view.rgb.type() != CV_8UC3 || view.rgb.size() != view.depth_m.size()))
    throw std::invalid_argument(what + ": colour image must be 8-bit 3-channel and of the depth image's size");

  TableSegmentation out;
  const Cloud::Ptr cloud = cloudInBase(view, T_base_cam, params, has_colour);
  out.cloud_points = cloud->size();
  const auto needed = static_cast<std::size_t>(std::ceil(params.min_plane_fraction * static_cast<double>(cloud->size())));
  if (cloud->size() < 3 || cloud->size() < params.min_cluster_points) {
    out.note = "too few valid depth readings (" + std::to_string(cloud->size()) + " points)";
    return out;
  }

  pcl::SACSegmentation<Point> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(params.max_plane_tilt_rad);
  seg.setDistanceThreshold(params.plane_threshold_m);
  seg.setMaxIterations(params.plane_max_iterations);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (coefficients.values.size() != 4 || inliers.indices.size() < needed) {
    out.note = "no horizontal plane holds " + num(100.0 * params.min_plane_fraction) + " % of the " +
               std::to_string(cloud->size()) + " points (largest: " + std::to_string(inliers.indices.size()) + ")";
    return out;
  }
  Eigen::Vector4d plane(coefficients.values[0], coefficients.values[1], coefficients.values[2], coefficients.values[3]);
  plane /= plane.head<3>().norm();
  if (plane.z() < 0) plane = -plane;  // "above" is along +z of the base
  out.plane_base = plane;
  out.plane_points = inliers.indices.size();

  Cloud::Ptr band(new Cloud);
  std::vector<double> heights;
  for (const Point& q : cloud->points) {
    const double h = plane.head<3>().dot(Eigen::Vector3d(q.x, q.y, q.z)) + plane.w();
    if (h < params.min_height_m || h > params.max_height_m) continue;
    band->push_back(q);
    heights.push_back(h);
  }
  out.band_points = band->size();
  if (band->size() < params.min_cluster_points) return out;

  pcl::search::KdTree<Point>::Ptr tree(new pcl::search::KdTree<Point>);
  tree->setInputCloud(band);
  pcl::EuclideanClusterExtraction<Point> extraction;
  extraction.setClusterTolerance(params.cluster_tolerance_m);
  extraction.setMinClusterSize(static_cast<pcl::uindex_t>(params.min_cluster_points));
  extraction.setMaxClusterSize(static_cast<pcl::uindex_t>(band->size()));
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(band);
  std::vector<pcl::PointIndices> groups;
  extraction.extract(groups);

  for (const pcl::PointIndices& group : groups) {
    TableCluster c;
    c.min_base = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    c.max_base = -c.min_base;
    Eigen::Vector3d rgb = Eigen::Vector3d::Zero();
    for (const auto i : group.indices) {
      const Point& q = (*band)[i];
      const Eigen::Vector3d p(q.x, q.y, q.z);
      c.centroid_base += p;
      rgb += Eigen::Vector3d(q.r, q.g, q.b);
      c.min_base = c.min_base.cwiseMin(p);
      c.max_base = c.max_base.cwiseMax(p);
      c.height_m = std::max(c.height_m, heights[static_cast<std::size_t>(i)]);
    }
    c.point_count = group.indices.size();
    c.centroid_base /= static_cast<double>(c.point_count);
    if (has_colour) c.mean_rgb = rgb / static_cast<double>(c.point_count);
    if (c.height_m > params.max_cluster_height_m) ++out.rejected_tall;
    else if (c.size_m() > params.max_cluster_size_m) ++out.rejected_wide;
    else out.clusters.push_back(c);
  }
  // Ties broken by position, so the order never depends on PCL's internal ordering.
  std::sort(out.clusters.begin(), out.clusters.end(), [](const TableCluster& a, const TableCluster& b) {
    if (a.point_count != b.point_count) return a.point_count > b.point_count;
    if (a.centroid_base.x() != b.centroid_base.x()) return a.centroid_base.x() < b.centroid_base.x();
    return a.centroid_base.y() < b.centroid_base.y();
  });
  return out;
}

std::vector<TableCluster> findTableClusters(const RgbdView& view, const Eigen::Isometry3d& T_base_cam,
                                            const TableClusterParams& params) {
  return segmentTable(view, T_base_cam, params).clusters;
}

}  // namespace servotree::servo
