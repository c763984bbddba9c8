// Scaling a TCP correction down to a maximum step (metres and radians), so no command is a jump.
#pragma once

#include <Eigen/Geometry>

namespace servotree::servo {

// The fraction s of motion A: translation scaled by s, rotation angle by s about the same axis.
Eigen::Isometry3d scaleMotion(const Eigen::Isometry3d& A, double s);

// The fraction s in (0, 1] of A (translation scaled by s, rotation angle by s about the same
// axis) that keeps |translation| <= max_translation_m and |angle| <= max_rotation_rad.
Eigen::Isometry3d limitStep(const Eigen::Isometry3d& A, double max_translation_m, double max_rotation_rad);

}  // namespace servotree::servo
