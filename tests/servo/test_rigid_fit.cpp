// Rigid fitting: exact fits, RANSAC with outliers, the 4-DoF variant, failure reasons, and the
// whole chain (rendered views -> flow -> correspondences -> fit) recovering a known motion.
#include <random>

#include <gtest/gtest.h>

#include "servotree/servo/correspondences.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/ransac_fit.hpp"
#include "servotree/servo/rigid_fit.hpp"
#include "support/pose_error.hpp"
#include "support/synthetic_scene.hpp"

namespace servotree::servo {
namespace {

using namespace testing;

Eigen::Matrix3Xd randomPoints(int n, std::mt19937& rng, double half_size_m = 0.05) {
  std::uniform_real_distribution<double> coord(-half_size_m, half_size_m);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = Eigen::Vector3d(coord(rng), coord(rng), 0.3 + coord(rng));
  return p;
}

Eigen::Matrix3Xd apply(const Eigen::Isometry3d& T, const Eigen::Matrix3Xd& p) {
  return (T.linear() * p).colwise() + T.translation();
}

const Eigen::Isometry3d kMotion = Eigen::Translation3d(0.012, -0.02, 0.007) *
                                  Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, -0.2, 1.0).normalized());

TEST(ServoRigidFit, ExactPointsGiveExactTransform) {
  std::mt19937 rng(1);
  const Eigen::Matrix3Xd src = randomPoints(20, rng);
  const auto T = fitRigid(src, apply(kMotion, src));
  ASSERT_TRUE(T);
  EXPECT_LT(translationError_m(*T, kMotion), 1e-10);
  EXPECT_LT(rotationError_rad(*T, kMotion), 1e-10);
}

TEST(ServoRigidFit, CollinearPointsAreDegenerate) {
  Eigen::Matrix3Xd line(3, 10);
  for (int i = 0; i < 10; ++i) line.col(i) = Eigen::Vector3d(0.01 * i, 0.02 * i, 0.3);
  EXPECT_TRUE(isDegenerate(line, FitDof::Full6));
  EXPECT_FALSE(fitRigid(line, apply(kMotion, line)));
  // A vertical line cannot fix yaw; a horizontal one can.
  Eigen::Matrix3Xd vertical(3, 10);
  for (int i = 0; i < 10; ++i) vertical.col(i) = Eigen::Vector3d(0.1, 0.1, 0.01 * i);
  EXPECT_TRUE(isDegenerate(vertical, FitDof::XyzYaw));
  EXPECT_FALSE(isDegenerate(line, FitDof::XyzYaw));
}

TEST(ServoRigidFit, FourDofFitIgnoresRollAndPitchNoise) {
  std::mt19937 rng(2);
  const Eigen::Matrix3Xd src = randomPoints(500, rng);
  const Eigen::Isometry3d yaw_motion = Eigen::Translation3d(0.01, 0.02, -0.005) * Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ());
  // Small random tilts about x and y per point cloud (as from a slightly tilted camera).
  const Eigen::Isometry3d tilt(Eigen::AngleAxisd(0.5 * kDeg, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(-0.5 * kDeg, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d centroid = src.rowwise().mean();
  const Eigen::Isometry3d tilt_about_centroid = Eigen::Translation3d(centroid) * tilt * Eigen::Translation3d(-centroid);
  const Eigen::Matrix3Xd dst = apply(yaw_motion * tilt_about_centroid, src);
  const auto T = fitRigid(src, dst, FitDof::XyzYaw);
  ASSERT_TRUE(T);
  // Result is a pure yaw: z axis preserved exactly.
  EXPECT_LT((T->linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT(rotationError_rad(*T, yaw_motion), 0.05 * kDeg);
  EXPECT_LT(translationError_m(*T, yaw_motion), 0.5e-3);
}

TEST(ServoRansac, RecoversTransformWithFortyPercentOutliers) {
  std::mt19937 rng(3);
  const int n = 1000;
  const Eigen::Matrix3Xd src = randomPoints(n, rng);
  Eigen::Matrix3Xd dst = apply(kMotion, src);
  std::normal_distribution<double> noise(0.0, 0.0003);
  std::uniform_real_distribution<double> wild(-0.1, 0.1);
  std::vector<bool> is_outlier(n, false);
  for (int i = 0; i < n; ++i) {
    if (i % 5 < 2) {  // 40 %
      dst.col(i) += Eigen::Vector3d(wild(rng), wild(rng), wild(rng));
      is_outlier[static_cast<std::size_t>(i)] = true;
    } else {
      dst.col(i) += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    }
  }
  RansacParams params;
  params.seed = 11;
  const FitResult result = fitRigidRansac(src, dst, params);
  ASSERT_TRUE(result) << result.message;
  EXPECT_LT(translationError_m(result.fit->T_dst_src, kMotion), 0.5e-3);
  EXPECT_LT(rotationError_rad(result.fit->T_dst_src, kMotion), 0.1 * kDeg);
  EXPECT_NEAR(result.fit->inlier_ratio, 0.6, 0.03);
  EXPECT_LT(result.fit->mean_residual_m, 1e-3);
  int wrong = 0;
  for (int i = 0; i < n; ++i) wrong += (result.fit->inliers[static_cast<std::size_t>(i)] == 1) == is_outlier[static_cast<std::size_t>(i)];
  EXPECT_LT(wrong, n / 50);
  // The adaptive count stops long before the cap at this inlier ratio.
  EXPECT_LT(result.fit->hypotheses, params.max_hypotheses);
  // Same seed, same answer.
  const FitResult again = fitRigidRansac(src, dst, params);
  EXPECT_TRUE(again.fit->T_dst_src.matrix() == result.fit->T_dst_src.matrix());
}

TEST(ServoRansac, FourDofVariantRecoversYawMotionWithOutliers) {
  std::mt19937 rng(4);
  const Eigen::Matrix3Xd src = randomPoints(400, rng);
  const Eigen::Isometry3d motion = Eigen::Translation3d(-0.01, 0.015, 0.004) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ());
  Eigen::Matrix3Xd dst = apply(motion, src);
  std::uniform_real_distribution<double> wild(-0.1, 0.1);
  for (int i = 0; i < 400; i += 3) dst.col(i) += Eigen::Vector3d(wild(rng), wild(rng), wild(rng));
  RansacParams params;
  params.dof = FitDof::XyzYaw;
  params.sample_size = 2;
  const FitResult result = fitRigidRansac(src, dst, params);
  ASSERT_TRUE(result) << result.message;
  EXPECT_LT(translationError_m(result.fit->T_dst_src, motion), 1e-6);
  EXPECT_LT(rotationError_rad(result.fit->T_dst_src, motion), 1e-6);
}

TEST(ServoRansac, EveryFailureHasAReason) {
  std::mt19937 rng(5);
  const Eigen::Matrix3Xd few = randomPoints(10, rng);
  FitResult r = fitRigidRansac(few, apply(kMotion, few));
  EXPECT_FALSE(r);
  EXPECT_EQ(r.reason, FitFailureReason::TooFewPoints);
  EXPECT_EQ(r.message, "10 correspondences, need at least 32");

  Eigen::Matrix3Xd line(3, 100);
  for (int i = 0; i < 100; ++i) line.col(i) = Eigen::Vector3d(0.001 * i, 0.0, 0.3);
  r = fitRigidRansac(line, apply(kMotion, line));
  EXPECT_EQ(r.reason, FitFailureReason::DegenerateGeometry);
  EXPECT_FALSE(r.message.empty());

  // Unrelated clouds: no hypothesis explains enough of them.
  const Eigen::Matrix3Xd a = randomPoints(200, rng), b = randomPoints(200, rng);
  r = fitRigidRansac(a, b);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.reason, FitFailureReason::NoConsensus);
  EXPECT_NE(r.message.find("inliers"), std::string::npos);

  RansacParams bad;
  bad.sample_size = 2;
  r = fitRigidRansac(a, a, bad);
  EXPECT_EQ(r.reason, FitFailureReason::InvalidInput);
  EXPECT_EQ(r.message, "sample_size 2 is below the minimum of 3 for a 6dof fit");
  r = fitRigidRansac(a, few);
  EXPECT_EQ(r.reason, FitFailureReason::InvalidInput);
}

// The full chain on rendered views: the camera moved by a known transform between them.
class ServoRenderedFit : public ::testing::Test {
 protected:
  void SetUp() override {
    const CameraIntrinsics K = defaultIntrinsics(256, 256);
    const Scene scene = blockScene(true, false);
    demo_ = render(scene, K, cameraLookingDown(0.0, 0.0, 0.25));
    live_ = render(scene, K, cameraLookingDown(0.006, -0.004, 0.255, 2.0 * kDeg));
    T_live_demo_ = live_.T_world_cam.inverse() * demo_.T_world_cam;
  }
  RenderedView demo_, live_;
  Eigen::Isometry3d T_live_demo_;
};

TEST_F(ServoRenderedFit, GroundTruthFlowRecoversCameraMotion) {
  const Correspondences c = findCorrespondences(demo_.view, demo_.mask(1), live_.view, groundTruthFlow(demo_, live_));
  const FitResult r = fitRigidRansac(c.points_demo_cam, c.points_live_cam);
  ASSERT_TRUE(r) << r.message;
  EXPECT_LT(translationError_m(r.fit->T_dst_src, T_live_demo_), 0.5e-3);
  EXPECT_LT(rotationError_rad(r.fit->T_dst_src, T_live_demo_), 0.1 * kDeg);
}

TEST_F(ServoRenderedFit, DisFlowRecoversCameraMotion) {
  // The whole static scene moves rigidly with the camera, so every pixel is a correspondence;
  // on the block alone DIS's smoothing towards the table's flow biases the tilt by ~0.15 deg.
  // The flow's input is contrast-normalised (flowInputGray), which costs about a hundredth of a
  // degree here against plain grey (0.115 against under 0.1) and keeps the flow working when
  // the light or the object's colour changes.
  const cv::Mat flow = makeOpticalFlow("dis:preset=medium")->compute(demo_.view.rgb, live_.view.rgb);
  const cv::Mat everything(demo_.view.rgb.size(), CV_8UC1, cv::Scalar(255));
  const Correspondences c = findCorrespondences(demo_.view, everything, live_.view, flow);
  const FitResult r = fitRigidRansac(c.points_demo_cam, c.points_live_cam);
  ASSERT_TRUE(r) << r.message;
  EXPECT_GT(r.fit->inlier_ratio, 0.5);
  EXPECT_LT(translationError_m(r.fit->T_dst_src, T_live_demo_), 0.5e-3);
  EXPECT_LT(rotationError_rad(r.fit->T_dst_src, T_live_demo_), 0.15 * kDeg);
}

}  // namespace
}  // namespace servotree::servo
