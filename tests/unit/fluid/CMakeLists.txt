frazil_add_test(NAME test_fluid_operators LABEL unit
  SOURCES test_gradient.cpp test_solver_basics.cpp test_sink_consistent_gradient.cpp
          test_tet_face_mean.cpp test_flux_velocity_reconstruction.cpp test_balanced_form_weight.cpp
  LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_pump_curve_inlet LABEL unit SOURCES test_pump_curve_inlet.cpp LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_mls_reconstruction LABEL unit
  SOURCES test_mls_face_reconstruction.cpp
  LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_monitors LABEL unit
  SOURCES test_monitors_forces.cpp test_monitors_fields.cpp test_monitors_error_norms.cpp
          test_profile_comparison.cpp
  LIBS frazil_fluid frazil_mesh_gmsh)
frazil_add_test(NAME test_fluid_inlet_profiles LABEL unit
  SOURCES test_inlet_profiles.cpp test_rectangular_duct_flow.cpp
  LIBS frazil_fluid frazil_mesh_gmsh)
frazil_add_test(NAME test_fluid_baffle LABEL unit SOURCES test_baffle_flow.cpp LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_total_pressure LABEL unit SOURCES test_total_pressure_inlet.cpp LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_flux_velocity_reconstruction_linear LABEL unit
  SOURCES test_flux_velocity_reconstruction_linear.cpp LIBS frazil_fluid)
