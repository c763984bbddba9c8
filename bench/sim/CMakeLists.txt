servotree_add_bench(bench_sim SOURCES bench_sim.cpp LIBS servotree_sim)
