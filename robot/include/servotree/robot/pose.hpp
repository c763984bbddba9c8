// Helpers for the 5-DoF "gripper pointing down" poses the shape-sorting task commands
// (position + yaw about the base z axis; docs/architecture.md, "The Robot interface").
#pragma once

#include <Eigen/Geometry>

namespace servotree::robot {

/// TCP pose with the tool z axis pointing straight down (-z of the base) and the given yaw:
/// rotation = Rz(yaw_rad) * Rx(pi). At yaw 0 the tool x axis is the base x axis.
Eigen::Isometry3d gripperDownPose(const Eigen::Vector3d& p_base_tcp_m, double yaw_rad);

/// Yaw of a (near) gripper-down pose: angle of the tool x axis projected on the base xy plane.
double yawOfGripperDown(const Eigen::Isometry3d& T_base_tcp);

/// Angle in (-pi, pi].
double wrapAngle(double angle_rad);

/// Angle of the rotation between two poses, in radians (0..pi).
double rotationDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace servotree::robot
