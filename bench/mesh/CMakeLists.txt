frazil_add_bench(bench_mesh SOURCES bench_mesh.cpp LIBS frazil_mesh)
