#include "servotree/sim/ik.hpp"

#include <cmath>
#include <nlopt.hpp>
#include <sstream>

#include "servotree/sim/rng.hpp"

namespace servotree::sim {
namespace {

struct Problem {
  Eigen::Isometry3d target;
  JointVector seed;
  double regularisation;
};

// Pose error: position in metres, orientation as the rotation-vector angle scaled by 0.1 m
// (an angle error of 1 rad weighs like 10 cm).
double cost(const JointVector& q, const Problem& p) {
  const Eigen::Isometry3d T = PandaModel::forwardTcp(q);
  const Eigen::Vector3d dp = T.translation() - p.target.translation();
  const Eigen::AngleAxisd dr(T.linear().transpose() * p.target.linear());
  const double angle = dr.angle();
  return dp.squaredNorm() + 0.01 * angle * angle + p.regularisation * (q - p.seed).squaredNorm();
}

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const Problem& p = *static_cast<const Problem*>(data);
  JointVector q = Eigen::Map<const JointVector>(x.data());
  const double f = cost(q, p);
  if (!grad.empty()) {
    // Central differences: the cost is a few 4x4 products, cheaper than deriving its exact
    // gradient through the rotation-vector log, and accurate to ~1e-10 here.
    const double h = 1e-7;
    for (int i = 0; i < 7; ++i) {
      JointVector a = q, b = q;
      a[i] += h;
      b[i] -= h;
      grad[i] = (cost(a, p) - cost(b, p)) / (2 * h);
    }
  }
  return f;
}

}  // namespace

IkResult solveIk(const Eigen::Isometry3d& target, const JointVector& q_seed, const IkOptions& o) {
  IkResult best;
  best.position_error_m = INFINITY;
  std::vector<double> lo(7), hi(7);
  for (int i = 0; i < 7; ++i) {
    lo[i] = PandaModel::kQMin_rad[i] + o.limit_margin_rad;
    hi[i] = PandaModel::kQMax_rad[i] - o.limit_margin_rad;
  }
  Rng rng(o.seed);
  for (int attempt = 0; attempt <= o.restarts; ++attempt) {
    JointVector start = q_seed;
    if (attempt > 0)
      for (int i = 0; i < 7; ++i) start[i] = rng.uniform(lo[i], hi[i]);
    for (int i = 0; i < 7; ++i) start[i] = std::min(std::max(start[i], lo[i]), hi[i]);
    Problem problem{target, start, 1e-9};
    nlopt::opt opt(nlopt::LD_SLSQP, 7);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(objective, &problem);
    opt.set_ftol_abs(1e-16);
    opt.set_xtol_abs(1e-10);
    opt.set_maxeval(300);
    std::vector<double> x(start.data(), start.data() + 7);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // NLopt throws on roundoff-limited stops; the point it reached is still checked below.
    }
    JointVector q = Eigen::Map<JointVector>(x.data());
    const Eigen::Isometry3d T = PandaModel::forwardTcp(q);
    const double pe = (T.translation() - target.translation()).norm();
    const double ae = Eigen::AngleAxisd(T.linear().transpose() * target.linear()).angle();
    if (pe + 0.1 * ae < best.position_error_m + 0.1 * best.angle_error_rad) {
      best.position_error_m = pe;
      best.angle_error_rad = ae;
      best.q = q;
    }
    if (pe <= o.position_tolerance_m && ae <= o.angle_tolerance_rad) {
      best.q = q;
      best.position_error_m = pe;
      best.angle_error_rad = ae;
      return best;
    }
  }
  std::ostringstream s;
  s << "no joint solution within limits: closest TCP is " << best.position_error_m * 1000 << " mm and "
    << best.angle_error_rad * 180 / M_PI << " deg away";
  // Which joints hold it back: those the closest solution leaves at their limits.
  if (best.q) {
    std::string at_limit;
    for (int i = 0; i < 7; ++i) {
      const bool low = (*best.q)[i] <= lo[i] + 1e-4, high = (*best.q)[i] >= hi[i] - 1e-4;
      if (!low && !high) continue;
      at_limit += (at_limit.empty() ? "" : ", ") + std::string("joint ") + std::to_string(i + 1) + " at its " +
                  (low ? "lower" : "upper") + " limit";
    }
    s << " (" << (at_limit.empty() ? "no joint at its limit: beyond the arm's reach" : at_limit) << ")";
  }
  best.message = s.str();
  best.q.reset();
  return best;
}

}  // namespace servotree::sim
