#include "servotree/servo/step_limit.hpp"

#include <algorithm>

namespace servotree::servo {

Eigen::Isometry3d limitStep(const Eigen::Isometry3d& A, double max_translation_m, double max_rotation_rad) {
  const Eigen::AngleAxisd rotation(A.linear());
  const double distance = A.translation().norm();
  double s = 1.0;
  if (distance > max_translation_m) s = std::min(s, max_translation_m / distance);
  if (rotation.angle() > max_rotation_rad) s = std::min(s, max_rotation_rad / rotation.angle());
  return s >= 1.0 ? A : scaleMotion(A, s);
}

Eigen::Isometry3d scaleMotion(const Eigen::Isometry3d& A, double s) {
  const Eigen::AngleAxisd rotation(A.linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(s * rotation.angle(), rotation.axis()).toRotationMatrix();
  out.translation() = s * A.translation();
  return out;
}

}  // namespace servotree::servo
