// Engine speed: loading + instantiating a ~1000-node tree from XML, and one full tick of it,
// bare and with each observer attached (the Groot2 publisher with no client and with a client
// polling statuses every millisecond). The tree: a Sequence of 100 Fallbacks, each with
// 8 AlwaysFailure and 1 AlwaysSuccess (1001 nodes, all visited every tick).
// Run: build/bin/bench_engine   (figures in docs/benchmarks.md)
#include <benchmark/benchmark.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>

#include "servotree/bt/factory.hpp"
#include "servotree/bt/loggers/groot2_publisher.hpp"
#include "servotree/bt/loggers/statistics_observer.hpp"
#include "servotree/bt/loggers/trace_file_logger.hpp"
#ifdef SERVOTREE_BENCH_GROOT2
#include <zmq.hpp>
#include <zmq_addon.hpp>
#endif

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

/// Ticks the wide tree for the benchmark with `Attached` (an observer or publisher built from
/// the tree and `args`) alive the whole time.
template <typename Attached, typename... Args>
void tickWith(benchmark::State& state, Args... args) {
  BehaviorTreeFactory factory;
  Tree tree = factory.createTreeFromText(wideTreeXml());
  Attached attached(tree, args...);
  for (auto _ : state) benchmark::DoNotOptimize(tree.tickExactlyOnce());
  reportPerNode(state);
}

/// Nothing attached.
struct Nothing {
  explicit Nothing(Tree&) {}
};

void BM_TickBare(benchmark::State& state) { tickWith<Nothing>(state); }
BENCHMARK(BM_TickBare);

void BM_TickWithStatistics(benchmark::State& state) { tickWith<StatisticsObserver>(state); }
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

#ifdef SERVOTREE_BENCH_GROOT2
constexpr unsigned kGroot2Port = 17667;

void BM_TickWithGroot2NoClient(benchmark::State& state) { tickWith<Groot2Publisher>(state, kGroot2Port); }
BENCHMARK(BM_TickWithGroot2NoClient);

// A client asking for every node's status each millisecond (Groot2 itself asks less often).
void BM_TickWithGroot2PollingClient(benchmark::State& state) {
  BehaviorTreeFactory factory;
  Tree tree = factory.createTreeFromText(wideTreeXml());
  Groot2Publisher publisher(tree, kGroot2Port);
  std::atomic<bool> polling{true};
  std::thread client([&] {
    zmq::context_t context;
    zmq::socket_t socket(context, zmq::socket_type::req);
    socket.set(zmq::sockopt::linger, 0);
    socket.set(zmq::sockopt::rcvtimeo, 1000);
    socket.connect("tcp://127.0.0.1:" + std::to_string(kGroot2Port));
    const std::string status_request{char(2), 'S', 1, 0, 0, 0};
    while (polling) {
      socket.send(zmq::buffer(status_request));
      std::vector<zmq::message_t> reply;
      if (!zmq::recv_multipart(socket, std::back_inserter(reply))) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  for (auto _ : state) benchmark::DoNotOptimize(tree.tickExactlyOnce());
  polling = false;
  client.join();
  state.counters["requests"] = double(publisher.requestsServed());
  reportPerNode(state);
}
BENCHMARK(BM_TickWithGroot2PollingClient);
#endif

}  // namespace
