// One SelectDemo tick over the 30-demo pool with the default distance (reprojection), as the
// sorting tree's first step does it: at the home pose of an unseen scene, comparing the wrist
// view with the first grasp frame of every demonstration. A tick observes (renders) once and
// ranks every candidate; the first tick also reads what is not cached yet and is reported apart.
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench_registry.hpp"
#include "machine_load.hpp"
#include "sim_rig.hpp"

namespace servotree::bench {
namespace {

constexpr std::uint64_t kSceneSeed = 1000;  // the first evaluation scene

void BM_SelectDemo(benchmark::State& state, BenchPool& pool, const std::string& distance) {
  SimRig rig(pool.scene(), pool.load(), kSceneSeed);
  bt::Tree tree = rig.factory->createTreeFromText(
      R"(<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T">)"
      R"(<SelectDemo distance=")" + distance + R"(" part="grasp"/></BehaviorTree></root>)");
  const auto first = std::chrono::steady_clock::now();
  if (tree.tickOnce() != bt::NodeStatus::SUCCESS) state.SkipWithError("SelectDemo found no demonstration");
  const double first_tick_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - first).count();

  rig.clock.reset();
  for (auto _ : state) benchmark::DoNotOptimize(tree.tickOnce());
  const double ticks = static_cast<double>(state.iterations());
  const ShareClock& clock = rig.clock;
  state.counters["candidates"] = static_cast<double>(rig.context->pool.size());
  state.counters["first_tick_ms"] = 1e3 * first_tick_s;
  state.counters["rendering_ms"] = 1e3 * clock.exclusiveSeconds(ShareClock::kRendering) / ticks;
  state.counters["flow_ms"] = 1e3 * clock.exclusiveSeconds(ShareClock::kFlow) / ticks;
  // The distances around the flow: grey images, warping the live view, colour differences, the
  // robust distance's footprints and fits.
  state.counters["ranking_rest_ms"] = 1e3 * clock.exclusiveSeconds(ShareClock::kRanking) / ticks;
  state.counters["load1"] = loadAverage1();
}

}  // namespace

void registerSelectDemoBenchmarks(BenchPool& pool) {
  // robust: SelectDemo's default; reprojection: the paper's distance, the default before it.
  for (const std::string distance : {"robust", "reprojection"})
    benchmark::RegisterBenchmark(("BM_SelectDemo/" + distance).c_str(),
                                 [&pool, distance](benchmark::State& state) { BM_SelectDemo(state, pool, distance); })
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Unit(benchmark::kMillisecond);
}

}  // namespace servotree::bench
