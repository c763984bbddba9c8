// The FlowControl "close enough" loss of a TCP correction A (demo-TCP to live-TCP motion):
// loss = xy_weight * |A_xy| + yaw_weight * |yaw| + z_weight * |A_z| (+ tilt_weight * tilt), by
// default |100 * A_xy| + 3 * |15 * yaw| + |50 * dz| / 3 (metres, radians); 0.2 ~ 2 mm in xy.
#pragma once

#include <Eigen/Geometry>

namespace servotree::servo {

struct LossWeights {
  double xy_per_m = 100.0;
  double yaw_per_rad = 45.0;     // 3 * 15
  double z_per_m = 50.0 / 3.0;
  // Tilt (angle between A's z axis and z): always 0 in the gripper-down 4-DoF mode; in 6-DoF mode
  // it keeps a roll/pitch error from passing as converged. Not part of FlowControl's loss.
  double tilt_per_rad = 45.0;
};

// Angle (radians) between A's rotated z axis and the z axis.
double tiltOf(const Eigen::Isometry3d& A);

// Rotation of A about its z axis (radians, -pi..pi), read from the rotated x axis.
double yawOf(const Eigen::Isometry3d& A);

double servoLoss(const Eigen::Isometry3d& A, const LossWeights& weights = {});

}  // namespace servotree::servo
