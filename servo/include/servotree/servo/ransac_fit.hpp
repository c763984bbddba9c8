// Robust rigid fit of paired 3-D points: RANSAC over minimal samples (seeded, adaptive number of
// hypotheses), refitted on the inliers. Returns the transform with its quality, or the reason
// there is none; never a stand-in identity.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "servotree/servo/rigid_fit.hpp"

namespace servotree::servo {

struct RansacParams {
  FitDof dof = FitDof::Full6;
  double inlier_threshold_m = 0.002;  // a pair is an inlier if |T * src - dst| < this
  int sample_size = 5;                // points a hypothesis (>= 3 for Full6, >= 2 for XyzYaw)
  int max_hypotheses = 1000;          // upper bound on hypotheses
  double confidence = 0.999;          // stop once a better hypothesis is this unlikely to exist
  std::uint64_t seed = 0;
  std::size_t min_points = 32;        // fewer correspondences: no fit
  std::size_t min_inliers = 16;       // fewer inliers for the best hypothesis: no fit
  int refit_iterations = 3;           // refit on inliers until the inlier set stops growing
  // Told the wall time of every fit in seconds, for benchmarks that split a control step's time
  // into its parts (bench/nodes); empty: no clock is read.
  std::function<void(double seconds)> on_fit_timed;
};

enum class FitFailureReason { InvalidInput, TooFewPoints, DegenerateGeometry, NoConsensus };
const char* toString(FitFailureReason reason);

struct RigidFit {
  Eigen::Isometry3d T_dst_src = Eigen::Isometry3d::Identity();  // dst ~ T_dst_src * src
  std::size_t inlier_count = 0;
  double inlier_ratio = 0.0;        // inliers / all pairs
  double mean_residual_m = 0.0;     // mean |T * src - dst| over the inliers
  std::vector<std::uint8_t> inliers;  // 1 per pair, 1 = inlier
  int hypotheses = 0;               // hypotheses drawn
};

// A fit or the reason for its absence.
struct FitResult {
  std::optional<RigidFit> fit;
  FitFailureReason reason = FitFailureReason::InvalidInput;  // meaningful when !fit
  std::string message;                                       // human-readable reason when !fit

  bool ok() const { return fit.has_value(); }
  explicit operator bool() const { return ok(); }
};

// RANSAC fit of dst ~ T * src (columns paired). Invalid parameters give reason InvalidInput.
FitResult fitRigidRansac(const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst, const RansacParams& params = {});

}  // namespace servotree::servo
