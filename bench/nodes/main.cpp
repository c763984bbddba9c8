// bench_nodes: the task layer's benchmarks on the simulated Panda (docs/benchmarks.md): the
// node layer's overhead per control step, a whole shape-sorting episode with its time shares,
// and SelectDemo over the 30-demo pool. Google Benchmark's own flags apply; --pool is ours.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "bench_registry.hpp"
#include "machine_load.hpp"

namespace {

constexpr const char* kUsage =
    "bench_nodes [--pool=DIR] [Google Benchmark flags]\n"
    "\n"
    "Benchmarks of the task layer on the simulated Panda (one EGL renderer, 256x256 wrist camera):\n"
    "  BM_ServoGraspPart/direct, /node   a demo's grasp part replayed by SequenceTracker directly\n"
    "                                    and by a ServoToFrame node ticked by the engine\n"
    "  BM_SortingEpisode/...             trees/shape_sorting.xml to its end, with time shares\n"
    "  BM_SelectDemo/robust|reprojection one SelectDemo tick over the pool, by that distance\n"
    "\n"
    "  --pool=DIR  the demonstration pool: every block of scenes 0-9 (30 demos), e.g. the one\n"
    "              `servotree run --sim` keeps in its cache. Also SERVOTREE_BENCH_POOL=DIR.\n"
    "              Without either, the benchmarks record their own into the build folder the\n"
    "              first time (servotree record, 2 workers: about 2 minutes on 2 cores) and\n"
    "              reuse it.\n"
    "\n"
    "The figures are for one core: LP_NUM_THREADS=0 taskset -c N bench_nodes (llvmpipe then\n"
    "renders in the calling thread). All benchmarks: about 2.5 minutes.\n"
    "Compare the two servo variants in one run with --benchmark_enable_random_interleaving=true.\n"
    "\n";

}  // namespace

int main(int argc, char** argv) {
  std::optional<std::string> pool_dir;
  if (const char* env = std::getenv("SERVOTREE_BENCH_POOL"); env && *env) pool_dir = env;
  std::vector<char*> args;  // ours taken out, the rest for Google Benchmark
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::strncmp(argv[i], "--pool=", 7) == 0) {
      pool_dir = argv[i] + 7;
      continue;
    }
    if (std::strcmp(argv[i], "--help") == 0) std::fputs(kUsage, stdout);
    args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;

  try {
    servotree::bench::BenchPool pool(pool_dir ? std::optional<std::filesystem::path>(*pool_dir) : std::nullopt);
    servotree::bench::registerServoOverheadBenchmarks(pool);
    servotree::bench::registerSortingEpisodeBenchmarks(pool);
    servotree::bench::registerSelectDemoBenchmarks(pool);
    benchmark::AddCustomContext("cpus_allowed", std::to_string(servotree::bench::cpusAllowed()));
    benchmark::AddCustomContext("load_average_at_start", std::to_string(servotree::bench::loadAverage1()));
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_nodes: %s\n", e.what());
    return 2;
  }
  benchmark::Shutdown();
  return 0;
}
