// RGB-D geometry: projection, bilinear sampling with invalid depth dropped, correspondences.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "servotree/servo/bilinear.hpp"
#include "servotree/servo/correspondences.hpp"
#include "servotree/servo/rgbd_geometry.hpp"
#include "support/synthetic_scene.hpp"

namespace servotree::servo {
namespace {

using namespace testing;

TEST(ServoGeometry, BackProjectionInvertsProjection) {
  const CameraIntrinsics K{200.0, 210.0, 63.5, 47.5, 128, 96};
  const Eigen::Vector3d p = backProject(K, 10.25, 80.75, 0.4);
  EXPECT_NEAR(p.z(), 0.4, 1e-12);
  const auto px = project(K, p);
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 10.25, 1e-9);
  EXPECT_NEAR(px->y(), 80.75, 1e-9);
  EXPECT_FALSE(project(K, Eigen::Vector3d(0.1, 0.1, -0.2)));
}

TEST(ServoBilinear, InterpolatesDepthAtSubPixelPositions) {
  cv::Mat depth(4, 4, CV_32FC1);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 4; ++u) depth.at<float>(v, u) = 0.5f + 0.001f * u + 0.002f * v;  // a plane
  const auto d = sampleDepthBilinear(depth, 1.25, 2.5);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 0.5 + 0.001 * 1.25 + 0.002 * 2.5, 1e-7);
  EXPECT_TRUE(sampleDepthBilinear(depth, 3.0, 3.0));   // last pixel exactly
  EXPECT_FALSE(sampleDepthBilinear(depth, 3.01, 1.0));  // beyond it
  EXPECT_FALSE(sampleDepthBilinear(depth, -0.01, 1.0));
  EXPECT_FALSE(sampleDepthBilinear(depth, std::nan(""), 1.0));
}

TEST(ServoBilinear, DropsMissingOutOfRangeAndEdgeDepth) {
  cv::Mat depth(4, 4, CV_32FC1, cv::Scalar(0.5f));
  depth.at<float>(1, 1) = 0.0f;
  EXPECT_FALSE(sampleDepthBilinear(depth, 0.5, 0.5));   // a neighbour has no reading
  EXPECT_TRUE(sampleDepthBilinear(depth, 0.0, 0.0));    // the missing one has zero weight
  depth.at<float>(1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(sampleDepthBilinear(depth, 1.2, 1.2));
  depth.at<float>(1, 1) = 9.0f;
  EXPECT_FALSE(sampleDepthBilinear(depth, 1.0, 1.0));   // beyond max_m
  depth.at<float>(1, 1) = 0.45f;                         // a 5 cm step: a depth edge
  EXPECT_FALSE(sampleDepthBilinear(depth, 0.5, 0.5));
  DepthLimits loose;
  loose.max_spread_m = 0.1;
  EXPECT_TRUE(sampleDepthBilinear(depth, 0.5, 0.5, loose));
}

TEST(ServoBilinear, InterpolatesColour) {
  cv::Mat rgb(2, 2, CV_8UC3, cv::Scalar(0, 0, 0));
  rgb.at<cv::Vec3b>(0, 1) = cv::Vec3b(100, 0, 40);
  const auto c = sampleColourBilinear(rgb, 0.25, 0.0);
  ASSERT_TRUE(c);
  EXPECT_NEAR((*c)[0], 25.0f, 1e-4);
  EXPECT_NEAR((*c)[2], 10.0f, 1e-4);
}

TEST(ServoCorrespondences, GroundTruthFlowGivesPointsRelatedByTheCameraMotion) {
  const CameraIntrinsics K = defaultIntrinsics(128, 128);
  const Scene scene = blockScene(true, false);
  const RenderedView demo = render(scene, K, cameraLookingDown(0.0, 0.0, 0.25));
  const RenderedView live = render(scene, K, cameraLookingDown(0.01, 0.005, 0.27, 0.1));
  const cv::Mat flow = groundTruthFlow(demo, live);
  const Correspondences c = findCorrespondences(demo.view, demo.mask(1), live.view, flow);
  EXPECT_EQ(c.mask_pixels, static_cast<std::size_t>(cv::countNonZero(demo.mask(1))));
  ASSERT_GT(c.size(), 0.8 * c.mask_pixels);
  const Eigen::Isometry3d T_live_demo = live.T_world_cam.inverse() * demo.T_world_cam;
  const Eigen::Matrix3Xd predicted = (T_live_demo.linear() * c.points_demo_cam).colwise() + T_live_demo.translation();
  // Sub-pixel sampling keeps the error far below a pixel's footprint (about 2 mm here).
  const double worst = (predicted - c.points_live_cam).colwise().norm().maxCoeff();
  EXPECT_LT(worst, 2e-4);
}

TEST(ServoCorrespondences, DropsPixelsWithoutDepthOrOutsideTheMaskOrFlowMask) {
  const CameraIntrinsics K = defaultIntrinsics(64, 64);
  const Scene scene = blockScene(true, false);
  RenderedView demo = render(scene, K, cameraLookingDown(0.0, 0.0, 0.25));
  const cv::Mat mask = demo.mask(1);
  const cv::Mat zero_flow(64, 64, CV_32FC2, cv::Scalar(0, 0));
  const std::size_t all = findCorrespondences(demo.view, mask, demo.view, zero_flow).size();
  demo.view.depth_m(cv::Rect(0, 0, 32, 64)) = 0.0f;  // left half has no depth
  const std::size_t half = findCorrespondences(demo.view, mask, demo.view, zero_flow).size();
  EXPECT_LT(half, all);
  EXPECT_GT(half, 0u);
  cv::Mat valid(64, 64, CV_8UC1, cv::Scalar(0));
  EXPECT_EQ(findCorrespondences(demo.view, mask, demo.view, zero_flow, valid).size(), 0u);
  const cv::Mat far_flow(64, 64, CV_32FC2, cv::Scalar(100, 0));
  EXPECT_EQ(findCorrespondences(demo.view, mask, demo.view, far_flow).size(), 0u);
}

TEST(ServoCorrespondences, MaskErosionDropsTheOutline) {
  const CameraIntrinsics K = defaultIntrinsics(64, 64);
  const RenderedView demo = render(blockScene(true, false), K, cameraLookingDown(0.0, 0.0, 0.25));
  const cv::Mat zero_flow(64, 64, CV_32FC2, cv::Scalar(0, 0));
  CorrespondenceParams p;
  const Correspondences all = findCorrespondences(demo.view, demo.mask(1), demo.view, zero_flow, {}, p);
  p.mask_erosion_px = 1;
  const Correspondences inner = findCorrespondences(demo.view, demo.mask(1), demo.view, zero_flow, {}, p);
  EXPECT_LT(inner.size(), all.size());
  EXPECT_GT(inner.size(), 0u);
  // Every kept pixel has all 8 neighbours inside the original mask.
  const cv::Mat mask = demo.mask(1);
  for (Eigen::Index i = 0; i < inner.pixels_demo.cols(); ++i) {
    const int u = static_cast<int>(inner.pixels_demo(0, i)), v = static_cast<int>(inner.pixels_demo(1, i));
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du) ASSERT_EQ(mask.at<std::uint8_t>(v + dv, u + du), 255);
  }
}

TEST(ServoCorrespondences, MaskErosionLeavesTheCallersMaskAlone) {
  const CameraIntrinsics K = defaultIntrinsics(64, 64);
  const RenderedView demo = render(blockScene(true, false), K, cameraLookingDown(0.0, 0.0, 0.25));
  const cv::Mat zero_flow(64, 64, CV_32FC2, cv::Scalar(0, 0));
  const cv::Mat mask = demo.mask(1);
  const cv::Mat before = mask.clone();
  CorrespondenceParams p;
  p.mask_erosion_px = 1;
  const std::size_t first = findCorrespondences(demo.view, mask, demo.view, zero_flow, {}, p).size();
  const std::size_t second = findCorrespondences(demo.view, mask, demo.view, zero_flow, {}, p).size();
  EXPECT_EQ(first, second);
  EXPECT_EQ(cv::countNonZero(mask != before), 0);
}

TEST(ServoCorrespondences, ThinningIsSeededAndExact) {
  const CameraIntrinsics K = defaultIntrinsics(64, 64);
  const RenderedView demo = render(blockScene(true, false), K, cameraLookingDown(0.0, 0.0, 0.25));
  const cv::Mat zero_flow(64, 64, CV_32FC2, cv::Scalar(0, 0));
  CorrespondenceParams p;
  p.max_count = 50;
  p.seed = 3;
  const Correspondences a = findCorrespondences(demo.view, demo.mask(1), demo.view, zero_flow, {}, p);
  const Correspondences b = findCorrespondences(demo.view, demo.mask(1), demo.view, zero_flow, {}, p);
  p.seed = 4;
  const Correspondences c = findCorrespondences(demo.view, demo.mask(1), demo.view, zero_flow, {}, p);
  ASSERT_EQ(a.size(), 50u);
  EXPECT_GT(a.valid_before_thinning, 50u);
  EXPECT_TRUE(a.pixels_demo == b.pixels_demo);
  EXPECT_FALSE(a.pixels_demo == c.pixels_demo);
}

TEST(ServoCorrespondences, WrongInputsAreNamed) {
  const CameraIntrinsics K = defaultIntrinsics(32, 32);
  const RenderedView v = render(blockScene(true, false), K, cameraLookingDown(0.0, 0.0, 0.25));
  const cv::Mat flow(32, 32, CV_32FC2, cv::Scalar(0, 0));
  EXPECT_THROW(findCorrespondences(v.view, cv::Mat(16, 16, CV_8UC1), v.view, flow), std::invalid_argument);
  RgbdView broken = v.view;
  broken.depth_m = cv::Mat(32, 32, CV_16UC1);
  try {
    findCorrespondences(v.view, v.mask(1), broken, flow);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "findCorrespondences: live view: depth image must be 32-bit float metres");
  }
}

}  // namespace
}  // namespace servotree::servo
