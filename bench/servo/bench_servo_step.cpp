// One full servo step (flow + correspondences + fit + control) at 256x256 and 640x480, with and
// without the forward-backward flow check, with DIS fast and medium.
#include <benchmark/benchmark.h>

#include "bench_scene.hpp"
#include "servotree/servo/servo_controller.hpp"

namespace servotree::servo::bench {
namespace {

void BM_ServoStep(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const bool consistency = state.range(2) != 0;
  const std::string spec = state.range(3) != 0 ? "dis:preset=medium" : "dis:preset=fast";
  const BenchPair pair = makePair(width, height);
  auto flow = makeOpticalFlow(spec);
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
  state.SetLabel(spec);
}
BENCHMARK(BM_ServoStep)
    ->ArgNames({"w", "h", "fb", "medium"})
    ->Args({256, 256, 0, 0})
    ->Args({640, 480, 0, 0})
    ->Args({256, 256, 1, 0})
    ->Args({640, 480, 1, 0})
    ->Args({256, 256, 0, 1})
    ->Args({640, 480, 0, 1})
    ->Args({256, 256, 1, 1})
    ->Args({640, 480, 1, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace servotree::servo::bench
