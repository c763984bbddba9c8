// Inverse kinematics for the Panda TCP, solved with NLopt (SLSQP) under the joint limits.
// Deterministic: restarts draw from a seeded generator, so the same call gives the same answer.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>

#include "servotree/sim/panda_model.hpp"

namespace servotree::sim {

struct IkOptions {
  double position_tolerance_m = 2e-4;
  double angle_tolerance_rad = 1e-3;
  int restarts = 8;             ///< extra random starts after the seed start fails
  double limit_margin_rad = 0.01;  ///< stay this far inside the joint limits
  std::uint64_t seed = 1;
};

struct IkResult {
  std::optional<JointVector> q;  ///< nullopt when unreachable within tolerance
  double position_error_m = 0;
  double angle_error_rad = 0;
  std::string message;  ///< why it failed
};

/// Joint angles putting the TCP at T_base_tcp, starting from q_seed (the solution closest to the
/// seed is favoured, so consecutive targets give smooth joint motion).
IkResult solveIk(const Eigen::Isometry3d& T_base_tcp, const JointVector& q_seed, const IkOptions& options = {});

}  // namespace servotree::sim
