// One full servo step (flow + correspondences + fit + control) at 256x256 and 640x480, with and
// without the forward-backward flow check.
#include <benchmark/benchmark.h>

#include "bench_scene.hpp"
#include "servotree/servo/servo_controller.hpp"

namespace servotree::servo::bench {
namespace {

void BM_ServoStep(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const bool consistency = state.range(2) != 0;
  const BenchPair pair = makePair(width, height);
  auto flow = makeOpticalFlow("dis");
  ServoParams params;
  params.match.check_consistency = consistency;
  KeyframeServo servo(DemoKeyframe::fromDemo(pair.demo, 0), 0.25, *flow, params);
  std::size_t correspondences = 0;
  for (auto _ : state) {
    servo.reset();  // keep every step a fresh first step (no step limit, same work)
    const ServoStep s = servo.step(pair.live);
    correspondences = s.match.correspondences.size();
    benchmark::DoNotOptimize(s);
  }
  state.counters["correspondences"] = static_cast<double>(correspondences);
}
BENCHMARK(BM_ServoStep)
    ->ArgNames({"w", "h", "fb"})
    ->Args({256, 256, 0})
    ->Args({640, 480, 0})
    ->Args({256, 256, 1})
    ->Args({640, 480, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace servotree::servo::bench
