#include <gtest/gtest.h>

#include "servotree/sim/camera.hpp"
#include "servotree/sim/expert.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/world.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim;

namespace {

CameraView lookingAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int w, int h) {
  CameraView v;
  v.intrinsics = d435Intrinsics(w, h);
  v.T_base_cam = lookAt(eye, target, Eigen::Vector3d::UnitX());
  return v;
}

Eigen::Vector3d backProject(const CameraView& v, int u, int r, double depth) {
  const auto& k = v.intrinsics;
  const Eigen::Vector3d p_cam((u - k.cx) / k.fx * depth, (r - k.cy) / k.fy * depth, depth);
  return v.T_base_cam * p_cam;
}

}  // namespace

TEST(Renderer, TableDepthMatchesTheTrueDistanceWithinAMillimetre) {
  World world(test::shippedScene("shape_sorting"), 1);
  Renderer renderer(world);
  // Straight down and tilted, over an empty part of the table.
  const CameraView views[] = {lookingAt({0.85, -0.45, 0.25}, {0.85, -0.45, 0.0}, 256, 256),
                              lookingAt({0.95, -0.35, 0.30}, {0.80, -0.50, 0.0}, 320, 240)};
  for (const CameraView& v : views) {
    const RenderedImages img = renderer.render(world, v);
    ASSERT_EQ(img.depth_m.rows, v.intrinsics.height);
    ASSERT_EQ(img.depth_m.cols, v.intrinsics.width);
    int table_pixels = 0;
    double worst = 0;
    for (int r = 0; r < img.depth_m.rows; ++r)
      for (int c = 0; c < img.depth_m.cols; ++c) {
        if (img.mask.at<std::uint16_t>(r, c) != kTableId) continue;
        ++table_pixels;
        // True depth: intersect the pixel's ray with the table plane z = 0.
        const Eigen::Vector3d d = v.T_base_cam.linear() * Eigen::Vector3d((c - v.intrinsics.cx) / v.intrinsics.fx,
                                                                          (r - v.intrinsics.cy) / v.intrinsics.fy, 1.0);
        const double truth = -v.T_base_cam.translation().z() / d.z();
        worst = std::max(worst, std::abs(img.depth_m.at<float>(r, c) - truth));
      }
    EXPECT_GT(table_pixels, img.depth_m.total() / 2);
    EXPECT_LT(worst, 1e-3);
  }
}

TEST(Renderer, EveryMaskIdBelongsToTheObjectThatIsThere) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  World world(scene, 4);
  SimRobotOptions options;
  SimRobot robot(world, options);
  Expert expert(robot, "square");
  while (expert.phase() != ExpertPhase::kPreGrasp) expert.step();  // wrist camera above the blocks
  const CameraView views[] = {wristView(scene.wrist_camera, world.T_base_tcp(), 256, 256), sceneView(scene, 320, 240)};
  std::set<int> seen;
  for (const CameraView& v : views) {
    const RenderedImages img = robot.renderer().render(world, v);
    for (int r = 0; r < img.mask.rows; ++r)
      for (int c = 0; c < img.mask.cols; ++c) {
        const int id = img.mask.at<std::uint16_t>(r, c);
        const float depth = img.depth_m.at<float>(r, c);
        seen.insert(id);
        if (id == kBackgroundId) {
          EXPECT_EQ(depth, 0.0f);
          continue;
        }
        ASSERT_GT(depth, 0.0f);
        const Eigen::Vector3d p = backProject(v, c, r, depth);
        if (id == kTableId) {  // top surface or the slab's sides
          EXPECT_LT(p.z(), 2e-3);
          EXPECT_GT(p.z(), -scene.table.thickness_m - 2e-3);
          const Eigen::Vector2d rel = p.head<2>() - scene.table.center_m;
          EXPECT_LT(std::abs(rel.x()), scene.table.size_m.x() / 2 + 2e-3);
          EXPECT_LT(std::abs(rel.y()), scene.table.size_m.y() / 2 + 2e-3);
          if (p.z() < -2e-3) {
            EXPECT_GT(std::max(std::abs(rel.x()) - scene.table.size_m.x() / 2, std::abs(rel.y()) - scene.table.size_m.y() / 2), -2e-3);
          }
        } else if (id >= kFirstBlockId) {
          const int b = id - kFirstBlockId;
          ASSERT_LT(b, world.blockCount());
          const Eigen::Vector3d local = world.blockPose(b).inverse() * p;
          const double reach = circumradius(scene.blocks[b].shape, scene.blocks[b].size_m) + 2e-3;
          EXPECT_LT(local.head<2>().norm(), reach) << scene.blocks[b].name;
          EXPECT_LT(std::abs(local.z()), scene.blocks[b].height_m / 2 + 2e-3) << scene.blocks[b].name;
        } else if (id == kBoxId) {
          const Eigen::Vector3d local = p - Eigen::Vector3d(scene.box.center_m.x(), scene.box.center_m.y(), 0);
          EXPECT_LT(std::abs(local.x()), scene.box.outer_size_m.x() / 2 + 2e-3);
          EXPECT_LT(std::abs(local.y()), scene.box.outer_size_m.y() / 2 + 2e-3);
          EXPECT_LT(p.z(), scene.box.outer_size_m.z() + 2e-3);
        } else {
          EXPECT_EQ(id, kRobotId);
        }
      }
  }
  for (int b = 0; b < world.blockCount(); ++b) EXPECT_TRUE(seen.count(kFirstBlockId + b)) << "block " << b;
  EXPECT_TRUE(seen.count(kBoxId));
}

TEST(Renderer, BlocksShowTheirColours) {
  const SceneSpec scene = test::shippedScene("shape_sorting");
  World world(scene, 4);
  Renderer renderer(world);
  const RenderedImages img = renderer.render(world, sceneView(scene, 320, 240));
  for (int b = 0; b < world.blockCount(); ++b) {
    cv::Scalar mean = cv::mean(img.rgb, img.mask == kFirstBlockId + b);
    const Eigen::Vector3d colour = scene.blocks[b].material.color;
    int brightest = 0;
    colour.maxCoeff(&brightest);
    for (int ch = 0; ch < 3; ++ch)
      if (ch != brightest && colour[ch] < colour[brightest] - 0.3) {
        EXPECT_GT(mean[brightest], mean[ch] + 30) << scene.blocks[b].name;
      }
  }
}

TEST(Renderer, LightingAndBackgroundOptionsChangeTheImage) {
  World world(test::shippedScene("shape_sorting"), 4);
  Renderer renderer(world);
  const CameraView v = sceneView(world.scene(), 160, 120);
  const RenderedImages normal = renderer.render(world, v);
  RenderOptions dark;
  dark.light_intensity_scale = 0.3;
  dark.background = Eigen::Vector3d(1.0, 0.0, 0.0);
  renderer.setOptions(dark);
  const RenderedImages changed = renderer.render(world, v);
  EXPECT_LT(cv::mean(changed.rgb, changed.mask == kTableId)[0], cv::mean(normal.rgb, normal.mask == kTableId)[0] - 20);
  EXPECT_NEAR(cv::mean(changed.rgb, changed.mask == kBackgroundId)[0], 255.0, 0.5);  // red, bar a stray edge pixel
  EXPECT_EQ(cv::countNonZero(changed.mask != normal.mask), 0);  // geometry unchanged
}

TEST(DepthNoise, GrowsWithDistanceAndRepeatsForASeed) {
  robot::CameraIntrinsics k = d435Intrinsics(200, 100);
  cv::Mat depth(100, 200, CV_32FC1);
  depth.colRange(0, 100).setTo(0.3);
  depth.colRange(100, 200).setTo(1.5);
  DepthNoiseSpec spec;
  spec.enabled = true;
  cv::Mat a = depth.clone(), b = depth.clone(), c = depth.clone();
  applyDepthNoise(a, k, spec, 3);
  applyDepthNoise(b, k, spec, 3);
  applyDepthNoise(c, k, spec, 4);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  EXPECT_GT(cv::countNonZero(a != c), 0);
  cv::Scalar m_near, s_near, m_far, s_far;
  cv::Mat valid = a > 0;
  cv::meanStdDev(a.colRange(0, 99), m_near, s_near, valid.colRange(0, 99));
  cv::meanStdDev(a.colRange(101, 200), m_far, s_far, valid.colRange(101, 200));
  EXPECT_NEAR(m_near[0], 0.3, 1e-3);
  EXPECT_NEAR(m_far[0], 1.5, 5e-3);
  EXPECT_GT(s_far[0], 10 * s_near[0]);  // sigma ~ z^2: 25x
  EXPECT_GT(cv::countNonZero(a.col(99) == 0), 10);  // the depth edge loses readings
}
