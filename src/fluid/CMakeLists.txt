add_library(frazil_fluid
  boundary_conditions.cpp
  fluid_params.cpp
  fluid_solver.cpp
  fv_geometry.cpp
  fv_pattern.cpp
  gradient.cpp
  mls_face_reconstruction.cpp
  momentum_predictor.cpp
  monitors.cpp
  piso_solver.cpp
  pressure_corrector.cpp
  pump_curve_inlet.cpp
  rhie_chow.cpp
  simple_solver.cpp
)
target_link_libraries(frazil_fluid PUBLIC frazil_core frazil_mesh frazil_linalg frazil_mls PRIVATE frazil_options)
