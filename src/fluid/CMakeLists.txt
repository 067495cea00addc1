add_library(frazil_fluid
  boundary_conditions.cpp
  fluid_params.cpp
  fluid_solver.cpp
  fv_geometry.cpp
  fv_pattern.cpp
  gradient.cpp
  momentum_predictor.cpp
  monitors.cpp
  piso_solver.cpp
  pressure_corrector.cpp
  rhie_chow.cpp
  simple_solver.cpp
)
target_link_libraries(frazil_fluid PUBLIC frazil_core frazil_mesh frazil_linalg PRIVATE frazil_options)
