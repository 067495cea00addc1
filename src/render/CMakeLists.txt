# frazil_render: figures (PNG/SVG/PDF) with cairo: colour maps, axes, field maps, particles and
# contact networks, time series, plane cuts of 3D meshes, and redrawing a run's figures from its
# results folder (its VTK files, read back through frazil_io, and its CSV files).
add_library(frazil_render
  axes.cpp
  log_axis.cpp
  csv_table.cpp
  deposit_map_figures.cpp
  canvas.cpp
  colormap.cpp
  coolwarm_table.cpp
  field_map.cpp
  figure_data.cpp
  legend.cpp
  map_figure.cpp
  monitor_figures.cpp
  particles_plot.cpp
  plane_cut.cpp
  results_figures.cpp
  run_comparison.cpp
  run_figures.cpp
  series_plot.cpp
  viridis_table.cpp
  vtk_snapshot.cpp
)
target_link_libraries(frazil_render PUBLIC frazil_core frazil_io PkgConfig::CAIRO PRIVATE frazil_options)
