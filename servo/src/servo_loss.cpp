#include "servotree/servo/servo_loss.hpp"

#include <algorithm>
#include <cmath>

namespace servotree::servo {

double yawOf(const Eigen::Isometry3d& A) { return std::atan2(A.linear()(1, 0), A.linear()(0, 0)); }

double tiltOf(const Eigen::Isometry3d& A) {
  return std::acos(std::clamp(A.linear()(2, 2), -1.0, 1.0));
}

double servoLoss(const Eigen::Isometry3d& A, const LossWeights& w) {
  return w.xy_per_m * A.translation().head<2>().norm() + w.yaw_per_rad * std::abs(yawOf(A)) +
         w.z_per_m * std::abs(A.translation().z()) + w.tilt_per_rad * tiltOf(A);
}

}  // namespace servotree::servo
