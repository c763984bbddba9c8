# Benchmarks of the task layer on the simulated Panda (issue 9): node-layer overhead, a whole
# sorting episode with its time shares, SelectDemo over 30 demos. Run: build/bin/bench_nodes
# --help (figures in docs/benchmarks.md). Its own main(): it takes --pool=DIR beside Google
# Benchmark's flags, and records its pool with the servotree command when it has none.
# Recover's figures (docs/recover.md, docs/benchmarks.md): records its three demos itself.
# Run: build/bin/bench_recover --benchmark_counters_tabular=true
if(TARGET servotree_sim)
  servotree_add_bench(bench_recover SOURCES bench_recover.cpp LIBS servotree_nodes servotree_sim_servo)
  # The task-node tests' rig and recorded demos (tests/nodes/nodes_test_util.hpp).
  target_include_directories(bench_recover PRIVATE ${PROJECT_SOURCE_DIR}/tests/nodes ${PROJECT_SOURCE_DIR}/tests/sim)
endif()

if(NOT TARGET servotree_sim OR NOT TARGET servotree)
  return()
endif()
add_executable(bench_nodes
  main.cpp
  bench_pool.cpp
  share_clock.cpp
  sim_rig.cpp
  bench_servo_overhead.cpp
  bench_sorting_episode.cpp
  bench_select_demo.cpp)
target_link_libraries(bench_nodes PRIVATE servotree_nodes servotree_sim benchmark::benchmark)
add_dependencies(bench_nodes servotree)
target_compile_definitions(bench_nodes PRIVATE
  SERVOTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SERVOTREE_COMMAND="$<TARGET_FILE:servotree>"
  SERVOTREE_BENCH_POOL_DIR="${CMAKE_BINARY_DIR}/bench_pools/shape_sorting-seeds-0-9")
