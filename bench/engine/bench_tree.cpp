// Engine speed: loading + instantiating a ~1000-node tree from XML, and one full tick of it,
// bare and with each observer attached. The tree: a Sequence of 100 Fallbacks, each with
// 8 AlwaysFailure and 1 AlwaysSuccess (1001 nodes, all visited every tick).
// Run: build/bin/bench_engine   (figures in docs/benchmarks.md)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "servotree/bt/factory.hpp"
#include "servotree/bt/loggers/statistics_observer.hpp"
#include "servotree/bt/loggers/trace_file_logger.hpp"

using namespace servotree::bt;

namespace {

constexpr int kFallbacks = 100;
constexpr int kFailuresPerFallback = 8;
constexpr int kNodes = 1 + kFallbacks * (kFailuresPerFallback + 2);

std::string wideTreeXml() {
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"Wide\">\n<BehaviorTree ID=\"Wide\">\n<Sequence>\n";
  for (int i = 0; i < kFallbacks; ++i) {
    xml += "  <Fallback>\n";
    for (int j = 0; j < kFailuresPerFallback; ++j) xml += "    <AlwaysFailure/>\n";
    xml += "    <AlwaysSuccess/>\n  </Fallback>\n";
  }
  return xml + "</Sequence>\n</BehaviorTree>\n</root>\n";
}

void BM_LoadAndInstantiate(benchmark::State& state) {
  const std::string xml = wideTreeXml();
  BehaviorTreeFactory factory;
  for (auto _ : state) {
    Tree tree = factory.createTreeFromText(xml);
    benchmark::DoNotOptimize(tree.rootNode());
  }
  state.counters["nodes"] = kNodes;
}
BENCHMARK(BM_LoadAndInstantiate)->Unit(benchmark::kMicrosecond);

// The two halves of the above: reading the XML, and building nodes from it.
void BM_LoadOnly(benchmark::State& state) {
  const std::string xml = wideTreeXml();
  BehaviorTreeFactory factory;
  for (auto _ : state) {
    factory.clearRegisteredBehaviorTrees();
    factory.registerBehaviorTreeFromText(xml);
  }
}
BENCHMARK(BM_LoadOnly)->Unit(benchmark::kMicrosecond);

void BM_InstantiateOnly(benchmark::State& state) {
  BehaviorTreeFactory factory;
  factory.registerBehaviorTreeFromText(wideTreeXml());
  for (auto _ : state) {
    Tree tree = factory.createTree("Wide");
    benchmark::DoNotOptimize(tree.rootNode());
  }
}
BENCHMARK(BM_InstantiateOnly)->Unit(benchmark::kMicrosecond);

void reportPerNode(benchmark::State& state) {
  state.counters["ns_per_node"] =
      benchmark::Counter(double(state.iterations()) * kNodes, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_TickBare(benchmark::State& state) {
  BehaviorTreeFactory factory;
  Tree tree = factory.createTreeFromText(wideTreeXml());
  for (auto _ : state) benchmark::DoNotOptimize(tree.tickExactlyOnce());
  reportPerNode(state);
}
BENCHMARK(BM_TickBare);

void BM_TickWithStatistics(benchmark::State& state) {
  BehaviorTreeFactory factory;
  Tree tree = factory.createTreeFromText(wideTreeXml());
  StatisticsObserver statistics(tree);
  for (auto _ : state) benchmark::DoNotOptimize(tree.tickExactlyOnce());
  reportPerNode(state);
}
BENCHMARK(BM_TickWithStatistics);

void BM_TickWithTraceFile(benchmark::State& state) {
  BehaviorTreeFactory factory;
  Tree tree = factory.createTreeFromText(wideTreeXml());
  const auto file = std::filesystem::temp_directory_path() / "servotree_bench_trace.jsonl";
  {
    TraceFileLogger trace(tree, file);
    for (auto _ : state) benchmark::DoNotOptimize(tree.tickExactlyOnce());
  }
  std::filesystem::remove(file);
  reportPerNode(state);
}
BENCHMARK(BM_TickWithTraceFile);

}  // namespace
