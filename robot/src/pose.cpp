#include "servotree/robot/pose.hpp"

#include <cmath>

#include "servotree/robot/robot.hpp"

namespace servotree::robot {

Eigen::Isometry3d gripperDownPose(const Eigen::Vector3d& p, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = p;
  return T;
}

double yawOfGripperDown(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d x = T.linear().col(0);
  return std::atan2(x.y(), x.x());
}

double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

double rotationDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TcpTarget TcpTarget::gripperDown(const Eigen::Vector3d& p, double yaw_rad) {
  TcpTarget t;
  t.T_base_tcp = gripperDownPose(p, yaw_rad);
  return t;
}

TcpTarget TcpTarget::fullPose(const Eigen::Isometry3d& T) {
  TcpTarget t;
  t.T_base_tcp = T;
  return t;
}

const char* toString(MotionState s) {
  switch (s) {
    case MotionState::kIdle: return "idle";
    case MotionState::kMoving: return "moving";
    case MotionState::kReached: return "reached";
    case MotionState::kBlocked: return "blocked";
    case MotionState::kFault: return "fault";
  }
  return "unknown";
}

}  // namespace servotree::robot
