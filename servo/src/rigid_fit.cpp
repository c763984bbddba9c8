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

namespace {

// Mean and covariance of a point set in one pass, without temporaries the size of the set.
void moments(const Eigen::Ref<const Eigen::Matrix3Xd>& p, Eigen::Vector3d& mean, Eigen::Matrix3d& covariance) {
  const double n = static_cast<double>(p.cols());
  mean = p.rowwise().sum() / n;
  covariance.setZero();
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    const Eigen::Vector3d d = p.col(i) - mean;
    covariance.noalias() += d * d.transpose();
  }
  covariance /= n;
}

bool degenerate(const Eigen::Matrix3d& covariance, FitDof dof) {
  if (dof == FitDof::XyzYaw) return std::sqrt(std::max(0.0, covariance(0, 0) + covariance(1, 1))) < kMinSpread_m;
  const Eigen::Vector3d eigen =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance, Eigen::EigenvaluesOnly).eigenvalues();  // ascending
  return std::sqrt(std::max(0.0, eigen[1])) < kMinSpread_m;
}

}  // namespace

bool isDegenerate(const Eigen::Ref<const Eigen::Matrix3Xd>& points, FitDof dof) {
  if (points.cols() < (dof == FitDof::Full6 ? 3 : 2)) return true;
  Eigen::Vector3d mean;
  Eigen::Matrix3d covariance;
  moments(points, mean, covariance);
  return degenerate(covariance, dof);
}

std::optional<Eigen::Isometry3d> fitRigid(const Eigen::Ref<const Eigen::Matrix3Xd>& src, const Eigen::Ref<const Eigen::Matrix3Xd>& dst, FitDof dof) {
  const Eigen::Index n = src.cols();
  if (dst.cols() != n || n < (dof == FitDof::Full6 ? 3 : 2)) return std::nullopt;
  Eigen::Vector3d mean_src, mean_dst;
  Eigen::Matrix3d cov_src, cov_dst;
  moments(src, mean_src, cov_src);
  moments(dst, mean_dst, cov_dst);
  if (degenerate(cov_src, dof) || degenerate(cov_dst, dof)) return std::nullopt;
  // Cross-covariance of the centred sets: H = sum (dst_i - mean_dst)(src_i - mean_src)^T.
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) H.noalias() += (dst.col(i) - mean_dst) * (src.col(i) - mean_src).transpose();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (dof == FitDof::Full6) {
    // Kabsch: R = U diag(1, 1, det(U V^T)) V^T maximises trace(R^T H), no reflection.
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d d(1.0, 1.0, (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0);
    T.linear() = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  } else {
    // 4-DoF: the yaw that best aligns the centred horizontal coordinates has a closed form,
    // atan2(sum cross, sum dot); z only shifts.
    const double cross = H(1, 0) - H(0, 1);  // sum (sx dy - sy dx)
    const double dot = H(0, 0) + H(1, 1);    // sum (sx dx + sy dy)
    T.linear() = Eigen::AngleAxisd(std::atan2(cross, dot), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  T.translation() = mean_dst - T.linear() * mean_src;
  if (!T.matrix().allFinite()) return std::nullopt;
  return T;
}

}  // namespace servotree::servo
