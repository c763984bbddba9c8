// Least-squares rigid transforms between paired 3-D point sets (no scale): full 6-DoF
// (Kabsch, SVD of the cross-covariance) or 4-DoF (translation + rotation about z, for the gripper-down mode).
// RANSAC around these is in ransac_fit.hpp.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace servotree::servo {

enum class FitDof {
  Full6,   // rotation and translation
  XyzYaw,  // translation and rotation about the z axis of the points' frame only
};
const char* toString(FitDof dof);  // "6dof" / "4dof"

// The rigid T minimising sum_i |T * src_i - dst_i|^2 under `dof`. src and dst have the same
// number of columns (>= 3 for Full6, >= 2 for XyzYaw). nullopt when the points do not fix the
// transform: coincident or collinear points (Full6), or no spread across z (XyzYaw).
std::optional<Eigen::Isometry3d> fitRigid(const Eigen::Ref<const Eigen::Matrix3Xd>& src, const Eigen::Ref<const Eigen::Matrix3Xd>& dst,
                                          FitDof dof = FitDof::Full6);

// True when `points` cannot fix a transform of this kind (see fitRigid).
bool isDegenerate(const Eigen::Ref<const Eigen::Matrix3Xd>& points, FitDof dof);

}  // namespace servotree::servo
