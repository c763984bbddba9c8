// Dense flow per backend at 256x256 and 640x480 (demo -> live, grey inputs cached as in servoing),
// on the whole image and in the demo block's region (as servoing and ranking call it).
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "bench_scene.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/flow_image.hpp"

namespace servotree::servo::bench {
namespace {

void BM_Flow(benchmark::State& state, const std::string& spec) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const BenchPair pair = makePair(width, height);
  const cv::Mat demo = flowInputGray(pair.demo.frames[0].rgb);
  const cv::Mat live = flowInputGray(pair.live.rgb);
  auto flow = makeOpticalFlow(spec);
  for (auto _ : state) benchmark::DoNotOptimize(flow->compute(demo, live));
  state.SetLabel(spec);
}

void BM_FlowInRegion(benchmark::State& state, const std::string& spec) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const BenchPair pair = makePair(width, height);
  const cv::Mat demo = flowInputGray(pair.demo.frames[0].rgb);
  const cv::Mat live = flowInputGray(pair.live.rgb);
  const cv::Rect region = cv::boundingRect(pair.demo.frames[0].mask);
  auto flow = makeOpticalFlow(spec);
  for (auto _ : state) benchmark::DoNotOptimize(flow->computeInRegion(demo, live, region));
  state.SetLabel(spec + " region " + std::to_string(region.width) + "x" + std::to_string(region.height));
}

#define SERVO_FLOW_BENCH(NAME, SPEC) \
  BENCHMARK_CAPTURE(BM_Flow, NAME, std::string(SPEC))->Args({256, 256})->Args({640, 480})->Unit(benchmark::kMillisecond)

BENCHMARK_CAPTURE(BM_FlowInRegion, dis_medium, std::string("dis:preset=medium"))
    ->Args({256, 256})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlowInRegion, dis_fast, std::string("dis:preset=fast"))
    ->Args({256, 256})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond);

SERVO_FLOW_BENCH(dis_ultrafast, "dis:preset=ultrafast");
SERVO_FLOW_BENCH(dis_fast, "dis:preset=fast");
SERVO_FLOW_BENCH(dis_medium, "dis:preset=medium");
SERVO_FLOW_BENCH(farneback, "farneback");
SERVO_FLOW_BENCH(rlof, "rlof");
SERVO_FLOW_BENCH(deepflow, "deepflow");
SERVO_FLOW_BENCH(dualtvl1, "dualtvl1");

}  // namespace
}  // namespace servotree::servo::bench
