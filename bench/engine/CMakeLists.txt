servotree_add_bench(bench_engine SOURCES bench_tree.cpp LIBS servotree::engine)
# The Groot2 publisher's cost, with a ZeroMQ client of the benchmark's own.
if(SERVOTREE_HAVE_ZMQ)
  find_package(cppzmq REQUIRED)
  target_link_libraries(bench_engine PRIVATE cppzmq)
  target_compile_definitions(bench_engine PRIVATE SERVOTREE_BENCH_GROOT2)
endif()
