# frazil_particles: Lagrangian particles with hard contacts (method.md §3).
add_library(frazil_particles
  particle_store.cpp
  analytic_fluid.cpp
  forces/drag_law.cpp
  forces/body_forces.cpp
  integrators/integrator.cpp
  neighbour/cell_grid.cpp
  neighbour/candidates.cpp
  contact/contact_problem.cpp
  contact/operators.cpp
  contact/solver.cpp
  contact/solver_uzawa.cpp
  contact/solver_apgd.cpp
  contact/solver_pgs.cpp
  contact/warm_start.cpp
  contact/contact_forces.cpp
  boundary_interactions.cpp
  particle_system.cpp
  particle_system_stages.cpp
)
target_link_libraries(frazil_particles PUBLIC frazil_core PRIVATE frazil_options)
