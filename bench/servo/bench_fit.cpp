// RANSAC rigid fit on 5000 correspondences with 30 % outliers, 6-DoF and 4-DoF.
#include <random>

#include <benchmark/benchmark.h>

#include "servotree/servo/ransac_fit.hpp"

namespace servotree::servo::bench {
namespace {

void BM_Fit5000(benchmark::State& state) {
  const FitDof dof = state.range(0) == 6 ? FitDof::Full6 : FitDof::XyzYaw;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> coord(-0.05, 0.05);
  std::normal_distribution<double> noise(0.0, 0.0005);
  const int n = 5000;
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  const Eigen::Isometry3d T = Eigen::Translation3d(0.01, -0.02, 0.005) *
                              Eigen::AngleAxisd(0.2, dof == FitDof::Full6 ? Eigen::Vector3d(0.2, 0.1, 1.0).normalized() : Eigen::Vector3d::UnitZ());
  for (int i = 0; i < n; ++i) {
    src.col(i) = Eigen::Vector3d(coord(rng), coord(rng), 0.3 + coord(rng));
    dst.col(i) = T * Eigen::Vector3d(src.col(i)) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (i % 10 < 3) dst.col(i) += Eigen::Vector3d(coord(rng), coord(rng), coord(rng));
  }
  RansacParams params;
  params.dof = dof;
  int hypotheses = 0;
  for (auto _ : state) {
    const FitResult r = fitRigidRansac(src, dst, params);
    if (!r) state.SkipWithError(r.message.c_str());
    hypotheses = r.fit->hypotheses;
    benchmark::DoNotOptimize(r);
  }
  state.counters["hypotheses"] = hypotheses;
}
BENCHMARK(BM_Fit5000)->Arg(6)->Arg(4)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace servotree::servo::bench
