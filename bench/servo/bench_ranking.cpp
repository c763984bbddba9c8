// Ranking N demonstrations (first frames, 256x256) against a live view, per distance.
#include <benchmark/benchmark.h>

#include "bench_scene.hpp"
#include "servotree/servo/mlp.hpp"
#include "servotree/servo/ranking.hpp"

namespace servotree::servo::bench {
namespace {

void BM_Ranking(benchmark::State& state, DistanceKind kind, const std::string& spec) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const BenchPair pair = makePair(256, 256);
  std::vector<Demonstration> demos;
  for (std::size_t i = 0; i < n; ++i) {
    Demonstration d = pair.demo;
    d.name = "demo_" + std::to_string(i);
    demos.push_back(d);
  }
  const DemoSet set = DemoSet::fromDemonstrations(std::move(demos));
  auto flow = makeOpticalFlow(spec);
  Mlp mlp({3, 64, 64, 32, 1}, 0);
  mlp.setInputNames({kLearnedInputNames[0], kLearnedInputNames[1], kLearnedInputNames[2]});
  SelectionParams params;
  params.distance = kind;
  params.mlp = &mlp;
  params.keep_diagnostics = false;
  for (auto _ : state) benchmark::DoNotOptimize(rankDemonstrations(pair.live, set, *flow, params));
  state.SetLabel(std::string(toString(kind)) + " " + spec);
}

#define SERVO_RANKING_BENCH(NAME, KIND, SPEC) \
  BENCHMARK_CAPTURE(BM_Ranking, NAME, KIND, std::string(SPEC))->Arg(10)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond)

SERVO_RANKING_BENCH(reprojection_fast, DistanceKind::Reprojection, "dis:preset=fast");
SERVO_RANKING_BENCH(reprojection_medium, DistanceKind::Reprojection, "dis:preset=medium");
SERVO_RANKING_BENCH(point_quality_fast, DistanceKind::PointQuality, "dis:preset=fast");
SERVO_RANKING_BENCH(learned_fast, DistanceKind::Learned, "dis:preset=fast");
SERVO_RANKING_BENCH(robust_medium, DistanceKind::Robust, "dis:preset=medium");
SERVO_RANKING_BENCH(learned_medium, DistanceKind::Learned, "dis:preset=medium");
SERVO_RANKING_BENCH(random, DistanceKind::Random, "dis");

}  // namespace
}  // namespace servotree::servo::bench
