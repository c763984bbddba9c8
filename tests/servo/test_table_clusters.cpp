// Table-top clusters from one RGB-D view (servo/table_clusters.hpp), on views of the test
// ray-caster: blocks on a textured table, seen straight down and from a tilted camera.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "servotree/servo/table_clusters.hpp"
#include "support/synthetic_scene.hpp"

namespace servotree::servo {
namespace {

using namespace testing;

Box block(double x, double y, double side_m, double height_m, double yaw_rad, int id) {
  Box b;
  b.T_world_box = Eigen::Translation3d(x, y, height_m / 2) * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
  b.half_extent_m = {side_m / 2, side_m / 2, height_m / 2};
  b.id = id;
  return b;
}

// A red 5 cm and a blue 4 cm block, 4 cm tall, on the table z = 0.
Scene twoBlocks() {
  Scene scene;
  scene.boxes.push_back(block(-0.08, 0.05, 0.05, 0.04, 0.4, 1));
  scene.boxes.back().colour = {220, 40, 30};
  scene.boxes.push_back(block(0.07, -0.04, 0.04, 0.04, -0.7, 2));
  scene.boxes.back().colour = {40, 80, 220};
  return scene;
}

// Horizontal distance between a cluster's centroid and a box's centre.
double offsetXy(const TableCluster& c, const Box& b) {
  return (c.centroid_base.head<2>() - b.T_world_box.translation().head<2>()).norm();
}

TEST(ServoTableClusters, TwoBlocksOnTheTableAreFoundWhereTheyAre) {
  const Scene scene = twoBlocks();
  const RenderedView v = render(scene, defaultIntrinsics(), cameraLookingDown(0.0, 0.0, 0.45, 0.3));
  const TableSegmentation seg = segmentTable(v.view, v.T_world_cam);
  ASSERT_TRUE(seg.plane_base);
  EXPECT_NEAR(seg.plane_base->z(), 1.0, 1e-3);
  EXPECT_NEAR(seg.plane_base->w(), 0.0, 1e-3);  // the table is z = 0
  ASSERT_EQ(seg.clusters.size(), 2u) << seg.note;
  // Most points first: the larger block.
  EXPECT_LT(offsetXy(seg.clusters[0], scene.boxes[0]), 0.01);
  EXPECT_LT(offsetXy(seg.clusters[1], scene.boxes[1]), 0.01);
  EXPECT_GT(seg.clusters[0].point_count, seg.clusters[1].point_count);
  for (const TableCluster& c : seg.clusters) {
    EXPECT_NEAR(c.height_m, 0.04, 0.004);
    EXPECT_GT(c.size_m(), 0.035);
    EXPECT_LT(c.size_m(), 0.075);
    ASSERT_TRUE(c.mean_rgb);
  }
  // Each cluster has its block's colour (the renderer shades it by 0.55-1).
  EXPECT_GT(seg.clusters[0].mean_rgb->x(), 2 * seg.clusters[0].mean_rgb->z());
  EXPECT_GT(seg.clusters[1].mean_rgb->z(), 2 * seg.clusters[1].mean_rgb->x());
  EXPECT_EQ(findTableClusters(v.view, v.T_world_cam).size(), 2u);
}

TEST(ServoTableClusters, EmptyTableHasNoClusters) {
  const RenderedView v = render(Scene{}, defaultIntrinsics(), cameraLookingDown(0.1, -0.2, 0.4));
  const TableSegmentation seg = segmentTable(v.view, v.T_world_cam);
  ASSERT_TRUE(seg.plane_base);
  EXPECT_GT(seg.plane_points, seg.cloud_points * 9 / 10);
  EXPECT_EQ(seg.band_points, 0u);
  EXPECT_TRUE(seg.clusters.empty());
}

// Holes and nonsense readings are dropped, and the colour image is optional.
TEST(ServoTableClusters, MissingAndInvalidDepthIsIgnored) {
  const Scene scene = twoBlocks();
  RenderedView v = render(scene, defaultIntrinsics(), cameraLookingDown(0.0, 0.0, 0.45, 0.3));
  // Holes through both blocks and the table, as a real depth camera leaves them.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int r = 0; r < v.view.depth_m.rows; ++r)
    for (int c = 0; c < v.view.depth_m.cols; ++c) {
      float& d = v.view.depth_m.at<float>(r, c);
      if ((r + c) % 7 == 0) d = 0.0f;
      else if ((r * 3 + c) % 11 == 0) d = nan;
      else if (c % 29 == 0) d = std::numeric_limits<float>::infinity();
      else if (r % 31 == 0) d = -0.3f;
    }
  v.view.rgb = cv::Mat();  // a depth camera alone
  const std::vector<TableCluster> clusters = findTableClusters(v.view, v.T_world_cam);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_LT(offsetXy(clusters[0], scene.boxes[0]), 0.01);
  EXPECT_LT(offsetXy(clusters[1], scene.boxes[1]), 0.01);
  EXPECT_FALSE(clusters[0].mean_rgb);

  v.view.depth_m.setTo(0.0f);
  const TableSegmentation none = segmentTable(v.view, v.T_world_cam);
  EXPECT_TRUE(none.clusters.empty());
  EXPECT_FALSE(none.plane_base);
  EXPECT_NE(none.note.find("too few valid depth readings"), std::string::npos) << none.note;
}

// A camera 35 degrees off the vertical, off to the side, on a robot whose base frame is not the
// world frame: the clusters are reported in the base frame the transform gives.
TEST(ServoTableClusters, TiltedCameraAndAnotherBaseFrame) {
  Scene scene = twoBlocks();
  Eigen::Isometry3d T_world_cam = cameraLookingDown(-0.25, 0.0, 0.40, 0.2);
  T_world_cam.linear() = Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitY()).toRotationMatrix() * T_world_cam.linear();
  T_world_cam.translation() = Eigen::Vector3d(-0.25, 0.0, 0.40);
  const RenderedView v = render(scene, defaultIntrinsics(), T_world_cam);
  ASSERT_GT(cv::countNonZero(v.mask(1)), 300);
  ASSERT_GT(cv::countNonZero(v.mask(2)), 300);

  const Eigen::Isometry3d T_base_world = Eigen::Translation3d(0.5, -0.2, 0.1) * Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ());
  const TableSegmentation seg = segmentTable(v.view, T_base_world * v.T_world_cam);
  ASSERT_TRUE(seg.plane_base);
  EXPECT_NEAR(seg.plane_base->w(), -0.1, 1e-3);  // the table is z = 0.1 in the base frame
  ASSERT_EQ(seg.clusters.size(), 2u) << seg.note;
  for (const Box& b : scene.boxes) {
    const Eigen::Vector3d p = T_base_world * b.T_world_box.translation();
    double nearest = 1.0;
    for (const TableCluster& c : seg.clusters) nearest = std::min(nearest, (c.centroid_base.head<2>() - p.head<2>()).norm());
    EXPECT_LT(nearest, 0.01) << "block " << b.id;
  }
  for (const TableCluster& c : seg.clusters) EXPECT_NEAR(c.height_m, 0.04, 0.004);
}

// Seen from the side, as the wrist camera sees the sorter box: an object taller than the height
// band shows its side up to the band's top; one longer than a block shows its length.
TEST(ServoTableClusters, TallAndWideObjectsAreNotBlocks) {
  Scene scene;
  scene.boxes.push_back(block(0.02, 0.06, 0.04, 0.04, 0.0, 1));
  scene.boxes.push_back(block(0.10, -0.02, 0.04, 0.11, 0.0, 2));
  Box wide = block(-0.02, -0.09, 0.04, 0.03, 0.0, 3);
  wide.half_extent_m.x() = 0.09;  // 18 cm long
  scene.boxes.push_back(wide);
  Eigen::Isometry3d T_world_cam = cameraLookingDown(-0.20, 0.0, 0.40);
  T_world_cam.linear() = Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()).toRotationMatrix() * T_world_cam.linear();
  const RenderedView v = render(scene, defaultIntrinsics(), T_world_cam);
  const TableSegmentation seg = segmentTable(v.view, v.T_world_cam);
  ASSERT_EQ(seg.clusters.size(), 1u);
  EXPECT_LT(offsetXy(seg.clusters[0], scene.boxes[0]), 0.01);
  EXPECT_EQ(seg.rejected_tall, 1u);
  EXPECT_GE(seg.rejected_wide, 1u);
}

TEST(ServoTableClusters, BadInputIsRejectedWithTheReason) {
  const RenderedView v = render(twoBlocks(), defaultIntrinsics(64, 64), cameraLookingDown(0.0, 0.0, 0.45));
  RgbdView wrong = v.view;
  wrong.depth_m = cv::Mat(64, 64, CV_16UC1, cv::Scalar(300));
  EXPECT_THROW(findTableClusters(wrong, v.T_world_cam), std::invalid_argument);
  wrong.depth_m = cv::Mat(32, 64, CV_32FC1, cv::Scalar(0.3f));
  EXPECT_THROW(findTableClusters(wrong, v.T_world_cam), std::invalid_argument);
  wrong = v.view;
  wrong.rgb = cv::Mat(64, 64, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(findTableClusters(wrong, v.T_world_cam), std::invalid_argument);
  TableClusterParams params;
  params.max_height_m = params.min_height_m;
  try {
    findTableClusters(v.view, v.T_world_cam, params);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_height_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace servotree::servo
