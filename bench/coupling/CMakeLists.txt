if(TARGET frazil_render)
  frazil_add_bench(bench_coupling_filter2d SOURCES bench_filter2d.cpp
                   LIBS frazil_coupling frazil_render)
endif()
frazil_add_bench(bench_coupling_interpolation SOURCES bench_interpolation.cpp LIBS frazil_coupling)
