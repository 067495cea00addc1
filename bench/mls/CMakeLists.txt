frazil_add_bench(bench_mls SOURCES bench_mls.cpp LIBS frazil_mls)
