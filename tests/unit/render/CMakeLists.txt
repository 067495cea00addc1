frazil_add_test(NAME test_render_colormap LABEL unit SOURCES test_render_colormap.cpp
                LIBS frazil_render)
frazil_add_test(NAME test_render_field_map LABEL unit SOURCES test_render_field_map.cpp
                LIBS frazil_render)
frazil_add_test(NAME test_render_particles LABEL unit SOURCES test_render_particles.cpp
                LIBS frazil_render)
frazil_add_test(NAME test_render_series LABEL unit SOURCES test_render_series.cpp
                LIBS frazil_render)
frazil_add_test(NAME test_render_run_figures LABEL unit SOURCES test_render_run_figures.cpp
                LIBS frazil_render)
frazil_add_test(NAME test_render_run_comparison LABEL unit SOURCES test_render_run_comparison.cpp
                LIBS frazil_render)
frazil_add_test(NAME test_render_log_axis LABEL unit SOURCES test_render_log_axis.cpp
                LIBS frazil_render)
frazil_add_test(NAME test_render_plane_cut LABEL unit SOURCES test_render_plane_cut.cpp
                LIBS frazil_render frazil_io frazil_mesh)
frazil_add_test(NAME test_render_monitor_figures LABEL unit SOURCES test_render_monitor_figures.cpp
                LIBS frazil_render)
