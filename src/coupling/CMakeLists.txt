# frazil_coupling: two-way coupling of the fluid and the particles (method.md §4) and the
# paper's filter-clogging case (Marechal et al. 2014 §4).
add_library(frazil_coupling
  particle_measure.cpp
  smoothing.cpp
  solid_fraction.cpp
  interpolation.cpp
  mls_interpolation.cpp
  drag_adapter.cpp
  momentum_exchange.cpp
  mass_flow_table.cpp
  injection_site.cpp
  injection.cpp
  coupling_modes.cpp
  coupled_fluid_provider.cpp
  particle_id_map.cpp
  coupling_params.cpp
  coupled_step.cpp
  coupled_step_stages.cpp
  coupled_step_closures.cpp
  coupled_step_particles.cpp
  particle_faults.cpp
  coupled_step_state.cpp
  deposit_monitor.cpp
  zone_face_locator.cpp
  zone_deposit.cpp
  zone_passage.cpp
  stall_monitor.cpp
  filter_monitors.cpp
  column_sums.cpp
  filter_case_params.cpp
  filter_case.cpp
  closest_point.cpp
  face_box_grid.cpp
  mesh_boundary_faces.cpp
  collapse_to_plane.cpp
  particle_boundaries.cpp
)
target_link_libraries(frazil_coupling PUBLIC frazil_core frazil_mesh frazil_fluid frazil_mls frazil_particles
                      PRIVATE frazil_options)
