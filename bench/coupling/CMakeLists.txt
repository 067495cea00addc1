if(TARGET frazil_render)
  frazil_add_bench(bench_coupling_filter2d SOURCES bench_filter2d.cpp
                   LIBS frazil_coupling frazil_render)
endif()
