#include "servotree/servo/rigid_fit.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace servotree::servo {

namespace {

// Points spread less than this (metres, RMS) along their second principal axis are treated as
// collinear: far below the noise of any depth camera, far above rounding error.
constexpr double kMinSpread_m = 1e-6;

}  // namespace

const char* toString(FitDof dof) { return dof == FitDof::XyzYaw ? "4dof" : "6dof"; }

bool isDegenerate(const Eigen::Matrix3Xd& points, FitDof dof) {
  const Eigen::Index n = points.cols();
  if (n < (dof == FitDof::Full6 ? 3 : 2)) return true;
  const Eigen::Vector3d mean = points.rowwise().mean();
  const Eigen::Matrix3Xd centred = points.colwise() - mean;
  if (dof == FitDof::XyzYaw) {
    // Yaw is fixed by any horizontal spread.
    return std::sqrt(centred.topRows<2>().squaredNorm() / n) < kMinSpread_m;
  }
  const Eigen::Matrix3d covariance = centred * centred.transpose() / static_cast<double>(n);
  const Eigen::Vector3d eigen = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance, Eigen::EigenvaluesOnly)
                                    .eigenvalues();  // ascending
  return std::sqrt(std::max(0.0, eigen[1])) < kMinSpread_m;
}

std::optional<Eigen::Isometry3d> fitRigid(const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst, FitDof dof) {
  if (src.cols() != dst.cols() || isDegenerate(src, dof) || isDegenerate(dst, dof)) return std::nullopt;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (dof == FitDof::Full6) {
    // Eigen's Umeyama without scale is the Kabsch solution, with the reflection case handled.
    T.matrix() = Eigen::umeyama(src, dst, false);
    if (!T.matrix().allFinite()) return std::nullopt;
    return T;
  }
  // 4-DoF: the yaw that best aligns the centred horizontal coordinates has a closed form,
  // atan2(sum cross, sum dot); z only shifts.
  const Eigen::Vector3d mean_src = src.rowwise().mean();
  const Eigen::Vector3d mean_dst = dst.rowwise().mean();
  double cross = 0.0, dot = 0.0;
  for (Eigen::Index i = 0; i < src.cols(); ++i) {
    const double sx = src(0, i) - mean_src.x(), sy = src(1, i) - mean_src.y();
    const double dx = dst(0, i) - mean_dst.x(), dy = dst(1, i) - mean_dst.y();
    cross += sx * dy - sy * dx;
    dot += sx * dx + sy * dy;
  }
  const double yaw = std::atan2(cross, dot);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = mean_dst - T.linear() * mean_src;
  return T;
}

}  // namespace servotree::servo
