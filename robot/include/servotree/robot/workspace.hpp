// The box of TCP positions (and the yaw range) a robot accepts targets in, in the robot base frame.
// Robot implementations check every target against it before moving, so no node can send the arm
// somewhere unsafe by mistake.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace servotree::robot {

/// Axis-aligned box of allowed TCP positions in the base frame, in metres.
struct Workspace {
  Eigen::Vector3d min_m{0.25, -0.45, 0.0};
  Eigen::Vector3d max_m{0.80, 0.45, 0.60};

  /// Throws std::invalid_argument naming the axis when min > max or a bound is not finite.
  void validate() const;

  /// nullopt when p_base_tcp lies inside (bounds included); otherwise a message naming the axis,
  /// the value and the bound it violates, e.g. "target z = -0.050 m is below the workspace
  /// minimum 0.000 m".
  std::optional<std::string> violation(const Eigen::Vector3d& p_base_tcp_m) const;
};

}  // namespace servotree::robot
