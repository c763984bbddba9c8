// Observation: what a default one holds, and that copies share their images (cv::Mat reference
// counting), so handing an observation from the robot to the servo library copies no pixels.
#include <gtest/gtest.h>

#include "servotree/types/observation.hpp"

namespace servotree::types {
namespace {

TEST(Observation, DefaultIsEmptyAtRestWithIdentityPoses) {
  const Observation o;
  EXPECT_TRUE(o.rgb.empty());
  EXPECT_TRUE(o.depth_m.empty());
  EXPECT_FALSE(o.intrinsics.problem().empty()) << "no camera model until a robot fills one in";
  EXPECT_TRUE(o.T_base_tcp.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(o.T_tcp_cam.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(o.gripper_width_m, 0.0);
  EXPECT_EQ(o.stamp_s, 0.0);
  EXPECT_TRUE(o.arm_at_rest);
}

TEST(Observation, CopiesShareTheImages) {
  Observation o;
  o.rgb = cv::Mat(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));
  o.depth_m = cv::Mat(4, 6, CV_32FC1, cv::Scalar(0.3));
  o.intrinsics = {5.0, 5.0, 2.5, 1.5, 6, 4};
  o.T_base_tcp.translation() = Eigen::Vector3d(0.4, -0.1, 0.3);

  const Observation copy = o;
  EXPECT_EQ(copy.rgb.data, o.rgb.data);
  EXPECT_EQ(copy.depth_m.data, o.depth_m.data);
  EXPECT_EQ(copy.intrinsics, o.intrinsics);
  EXPECT_TRUE(copy.T_base_tcp.isApprox(o.T_base_tcp));

  o.depth_m.at<float>(1, 2) = 0.0f;  // a pixel without a reading, written through the original
  EXPECT_EQ(copy.depth_m.at<float>(1, 2), 0.0f);
}

}  // namespace
}  // namespace servotree::types
