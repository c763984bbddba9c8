// The FlowControl "close enough" loss of a TCP correction A (demo-TCP to live-TCP motion):
// loss = xy_weight * |A_xy| + yaw_weight * |yaw| + z_weight * |A_z|, by default
// |100 * A_xy| + 3 * |15 * yaw| + |50 * dz| / 3 (metres, radians). About 0.2 ~ 2 mm in xy.
#pragma once

#include <Eigen/Geometry>

namespace servotree::servo {

struct LossWeights {
  double xy_per_m = 100.0;
  double yaw_per_rad = 45.0;     // 3 * 15
  double z_per_m = 50.0 / 3.0;
};

// Rotation of A about its z axis (radians, -pi..pi), read from the rotated x axis.
double yawOf(const Eigen::Isometry3d& A);

double servoLoss(const Eigen::Isometry3d& A, const LossWeights& weights = {});

}  // namespace servotree::servo
