servotree_add_bench(bench_engine SOURCES bench_tree.cpp LIBS servotree::engine)
