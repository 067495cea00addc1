# frazil_render: figures (PNG/SVG/PDF) with cairo: colour maps, axes, field maps, particles and
# contact networks, time series, and redrawing a run's figures from its results folder.
add_library(frazil_render
  axes.cpp
  log_axis.cpp
  csv_table.cpp
  canvas.cpp
  colormap.cpp
  coolwarm_table.cpp
  field_map.cpp
  figure_data.cpp
  legend.cpp
  map_figure.cpp
  particles_plot.cpp
  run_comparison.cpp
  run_figures.cpp
  series_plot.cpp
  viridis_table.cpp
)
target_link_libraries(frazil_render PUBLIC frazil_core PkgConfig::CAIRO PRIVATE frazil_options)
