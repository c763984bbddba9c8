// Ranking N demonstrations (first frames, 256x256) against a live view, per distance.
#include <benchmark/benchmark.h>

#include "bench_scene.hpp"
#include "servotree/servo/mlp.hpp"
#include "servotree/servo/ranking.hpp"

namespace servotree::servo::bench {
namespace {

void BM_Ranking(benchmark::State& state, DistanceKind kind) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const BenchPair pair = makePair(256, 256);
  std::vector<Demonstration> demos;
  for (std::size_t i = 0; i < n; ++i) {
    Demonstration d = pair.demo;
    d.name = "demo_" + std::to_string(i);
    demos.push_back(d);
  }
  const DemoSet set = DemoSet::fromDemonstrations(std::move(demos));
  auto flow = makeOpticalFlow("dis");
  const Mlp mlp({3, 64, 64, 32, 1}, 0);
  SelectionParams params;
  params.distance = kind;
  params.mlp = &mlp;
  params.keep_diagnostics = false;
  for (auto _ : state) benchmark::DoNotOptimize(rankDemonstrations(pair.live, set, *flow, params));
  state.SetLabel(toString(kind));
}

#define SERVO_RANKING_BENCH(NAME, KIND) \
  BENCHMARK_CAPTURE(BM_Ranking, NAME, KIND)->Arg(10)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond)

SERVO_RANKING_BENCH(reprojection, DistanceKind::Reprojection);
SERVO_RANKING_BENCH(point_quality, DistanceKind::PointQuality);
SERVO_RANKING_BENCH(learned, DistanceKind::Learned);
SERVO_RANKING_BENCH(random, DistanceKind::Random);

}  // namespace
}  // namespace servotree::servo::bench
