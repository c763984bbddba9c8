#include <gtest/gtest.h>

#include <cmath>

#include "servotree/robot/pose.hpp"
#include "servotree/robot/robot.hpp"

using namespace servotree::robot;

TEST(GripperDownPose, ToolZPointsDownAndYawRoundTrips) {
  for (double yaw : {-3.0, -1.2, 0.0, 0.4, 2.9}) {
    const Eigen::Isometry3d T = gripperDownPose({0.5, 0.1, 0.2}, yaw);
    EXPECT_NEAR((T.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(wrapAngle(yawOfGripperDown(T) - yaw), 0.0, 1e-12);
    EXPECT_NEAR((T.translation() - Eigen::Vector3d(0.5, 0.1, 0.2)).norm(), 0.0, 1e-15);
  }
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5 + 4 * M_PI), 0.5, 1e-12);
}

TEST(RotationDistance, IsTheYawDifferenceForGripperDownPoses) {
  const auto a = gripperDownPose({0, 0, 0}, 0.2);
  const auto b = gripperDownPose({0, 0, 0}, 0.5);
  EXPECT_NEAR(rotationDistance(a, b), 0.3, 1e-12);
}

TEST(TcpTarget, GripperDownAndFullPoseCarryThePose) {
  const auto t = TcpTarget::gripperDown({0.4, 0.0, 0.3}, 1.0);
  EXPECT_NEAR(yawOfGripperDown(t.T_base_tcp), 1.0, 1e-12);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_TRUE(TcpTarget::fullPose(T).T_base_tcp.isApprox(T));
  EXPECT_STREQ(toString(MotionState::kBlocked), "blocked");
}
