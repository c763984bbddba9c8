// The benchmark families of bench_nodes, registered by main() once the pool is known (each file
// registers its own; the pool is handed in, not kept in a global).
#pragma once

#include "bench_pool.hpp"

namespace servotree::bench {

/// bench_servo_overhead.cpp: ServoToFrame through the engine vs SequenceTracker driven directly.
void registerServoOverheadBenchmarks(BenchPool& pool);
/// bench_sorting_episode.cpp: trees/shape_sorting.xml, whole episodes, with the time shares.
void registerSortingEpisodeBenchmarks(BenchPool& pool);
/// bench_select_demo.cpp: one SelectDemo tick over the 30-demo pool.
void registerSelectDemoBenchmarks(BenchPool& pool);

}  // namespace servotree::bench
