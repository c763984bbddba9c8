// Translation (metres) and rotation (radians) difference of two poses, for assertions.
#pragma once

#include <cmath>

#include <Eigen/Geometry>

namespace servotree::servo::testing {

inline double translationError_m(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

inline double rotationError_rad(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

inline constexpr double kDeg = M_PI / 180.0;

}  // namespace servotree::servo::testing
