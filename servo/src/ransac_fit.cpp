#include "servotree/servo/ransac_fit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "servotree/servo/stage_clock.hpp"

namespace servotree::servo {

const char* toString(FitFailureReason reason) {
  switch (reason) {
    case FitFailureReason::InvalidInput: return "invalid input";
    case FitFailureReason::TooFewPoints: return "too few points";
    case FitFailureReason::DegenerateGeometry: return "degenerate geometry";
    case FitFailureReason::NoConsensus: return "no consensus";
  }
  return "unknown";
}

namespace {

FitResult failure(FitFailureReason reason, const std::string& message) {
  FitResult result;
  result.reason = reason;
  result.message = message;
  return result;
}

// Squared residuals |T * src - dst|^2 for every pair, into `out` (sized once by the caller: a
// fresh 5000-point temporary per hypothesis made the allocator return memory to the system and
// fetch it again, which cost more than the arithmetic).
void squaredResiduals(const Eigen::Isometry3d& T, const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst,
                      Eigen::ArrayXd& out) {
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d t = T.translation();
  out.resize(src.cols());
  for (Eigen::Index i = 0; i < src.cols(); ++i) out[i] = (R * src.col(i) + t - dst.col(i)).squaredNorm();
}

struct Score {
  std::size_t inliers = 0;
  double residual_sum = 0.0;  // of the inliers' distances, to break ties
  bool betterThan(const Score& o) const {
    return inliers > o.inliers || (inliers == o.inliers && residual_sum < o.residual_sum);
  }
};

Score score(const Eigen::ArrayXd& squared, double threshold_sq) {
  Score s;
  for (Eigen::Index i = 0; i < squared.size(); ++i)
    if (squared[i] < threshold_sq) {
      ++s.inliers;
      s.residual_sum += std::sqrt(squared[i]);
    }
  return s;
}

// Hypotheses needed to draw an all-inlier sample with `confidence`, at inlier ratio w.
int hypothesesNeeded(double w, int sample_size, double confidence, int max_hypotheses) {
  const double all_inliers = std::pow(w, sample_size);
  if (all_inliers >= 1.0 - 1e-12) return 1;
  if (all_inliers <= 1e-12) return max_hypotheses;
  const double n = std::log(1.0 - confidence) / std::log(1.0 - all_inliers);
  return static_cast<int>(std::min<double>(max_hypotheses, std::ceil(n)));
}

FitResult fitUntimed(const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst, const RansacParams& params) {
  const int min_sample = params.dof == FitDof::Full6 ? 3 : 2;
  if (src.cols() != dst.cols()) {
    std::ostringstream m;
    m << "src has " << src.cols() << " points but dst has " << dst.cols();
    return failure(FitFailureReason::InvalidInput, m.str());
  }
  if (params.sample_size < min_sample)
    return failure(FitFailureReason::InvalidInput, "sample_size " + std::to_string(params.sample_size) +
                                                       " is below the minimum of " + std::to_string(min_sample) +
                                                       " for a " + toString(params.dof) + " fit");
  if (!(params.inlier_threshold_m > 0.0))
    return failure(FitFailureReason::InvalidInput, "inlier_threshold_m must be positive");
  if (!(params.confidence > 0.0 && params.confidence < 1.0))
    return failure(FitFailureReason::InvalidInput, "confidence must be in (0, 1)");
  if (params.max_hypotheses < 1) return failure(FitFailureReason::InvalidInput, "max_hypotheses must be >= 1");
  if (!src.allFinite() || !dst.allFinite())
    return failure(FitFailureReason::InvalidInput, "points must be finite");

  const std::size_t n = static_cast<std::size_t>(src.cols());
  const std::size_t needed = std::max<std::size_t>({params.min_points, static_cast<std::size_t>(params.sample_size), 1});
  if (n < needed)
    return failure(FitFailureReason::TooFewPoints,
                   std::to_string(n) + " correspondences, need at least " + std::to_string(needed));
  if (isDegenerate(src, params.dof) || isDegenerate(dst, params.dof))
    return failure(FitFailureReason::DegenerateGeometry,
                   std::string("the points are coincident or collinear; they cannot fix a ") + toString(params.dof) +
                       " transform");

  const double threshold_sq = params.inlier_threshold_m * params.inlier_threshold_m;
  std::mt19937_64 rng(params.seed);
  std::uniform_int_distribution<Eigen::Index> pick(0, static_cast<Eigen::Index>(n) - 1);
  std::vector<Eigen::Index> sample(static_cast<std::size_t>(params.sample_size));

  std::optional<Eigen::Isometry3d> best_T;
  Score best;
  Eigen::ArrayXd squared(src.cols());
  Eigen::Matrix3Xd sample_src(3, params.sample_size), sample_dst(3, params.sample_size);
  int budget = params.max_hypotheses;
  int drawn = 0;
  for (; drawn < budget; ++drawn) {
    for (std::size_t k = 0; k < sample.size(); ++k) {
      Eigen::Index candidate;
      do candidate = pick(rng);
      while (std::find(sample.begin(), sample.begin() + static_cast<long>(k), candidate) != sample.begin() + static_cast<long>(k));
      sample[k] = candidate;
    }
    for (std::size_t k = 0; k < sample.size(); ++k) {
      sample_src.col(static_cast<Eigen::Index>(k)) = src.col(sample[k]);
      sample_dst.col(static_cast<Eigen::Index>(k)) = dst.col(sample[k]);
    }
    const auto T = fitRigid(sample_src, sample_dst, params.dof);
    if (!T) continue;  // a degenerate sample counts against the budget but proposes nothing
    squaredResiduals(*T, src, dst, squared);
    const Score s = score(squared, threshold_sq);
    if (!best_T || s.betterThan(best)) {
      best = s;
      best_T = T;
      budget = std::max(1, hypothesesNeeded(static_cast<double>(s.inliers) / n, params.sample_size,
                                            params.confidence, params.max_hypotheses));
    }
  }
  const std::size_t min_inliers = std::max<std::size_t>(params.min_inliers, static_cast<std::size_t>(params.sample_size));
  if (!best_T || best.inliers < min_inliers)
    return failure(FitFailureReason::NoConsensus,
                   "best of " + std::to_string(drawn) + " hypotheses has " + std::to_string(best.inliers) +
                       " inliers within " + std::to_string(params.inlier_threshold_m * 1000.0) + " mm, need " +
                       std::to_string(min_inliers));

  // Refit on the inliers while that does not lose inliers.
  Eigen::Isometry3d T = *best_T;
  squaredResiduals(T, src, dst, squared);
  Eigen::ArrayXd refit_squared(src.cols());
  Eigen::Matrix3Xd inlier_src(3, src.cols()), inlier_dst(3, src.cols());
  for (int it = 0; it < params.refit_iterations; ++it) {
    Eigen::Index k = 0;
    for (Eigen::Index i = 0; i < squared.size(); ++i)
      if (squared[i] < threshold_sq) {
        inlier_src.col(k) = src.col(i);
        inlier_dst.col(k) = dst.col(i);
        ++k;
      }
    const auto refit = fitRigid(inlier_src.leftCols(k), inlier_dst.leftCols(k), params.dof);
    if (!refit) break;
    squaredResiduals(*refit, src, dst, refit_squared);
    const Score s = score(refit_squared, threshold_sq);
    if (s.inliers < best.inliers) break;
    const bool changed = s.inliers != best.inliers;
    T = *refit;
    squared.swap(refit_squared);
    best = s;
    if (!changed) break;
  }

  RigidFit fit;
  fit.T_dst_src = T;
  fit.inliers.assign(n, 0);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (squared[static_cast<Eigen::Index>(i)] < threshold_sq) {
      fit.inliers[i] = 1;
      ++fit.inlier_count;
      sum += std::sqrt(squared[static_cast<Eigen::Index>(i)]);
    }
  fit.inlier_ratio = static_cast<double>(fit.inlier_count) / n;
  fit.mean_residual_m = fit.inlier_count ? sum / fit.inlier_count : 0.0;
  fit.hypotheses = drawn;
  FitResult result;
  result.fit = std::move(fit);
  return result;
}

}  // namespace

FitResult fitRigidRansac(const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst, const RansacParams& params) {
  const ScopedStage timed(Stage::kFit);
  if (!params.on_fit_timed) return fitUntimed(src, dst, params);
  const auto start = std::chrono::steady_clock::now();
  FitResult result = fitUntimed(src, dst, params);
  params.on_fit_timed(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return result;
}

}  // namespace servotree::servo
