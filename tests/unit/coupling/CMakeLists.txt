frazil_add_test(NAME test_coupling_closures LABEL unit
  SOURCES test_coupling_closures.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_deposition LABEL unit
  SOURCES test_coupling_deposition.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_injection LABEL unit
  SOURCES test_coupling_injection.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_exchange LABEL unit
  SOURCES test_coupling_exchange.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_interpolation LABEL unit
  SOURCES test_coupling_interpolation.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_stall_monitor LABEL unit
  SOURCES test_coupling_stall_monitor.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_particle_id_map LABEL unit
  SOURCES test_coupling_particle_id_map.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_column_sums LABEL unit
  SOURCES test_coupling_column_sums.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_zone_face_locator LABEL unit
  SOURCES test_coupling_zone_face_locator.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_zone_deposit LABEL unit
  SOURCES test_coupling_zone_deposit.cpp LIBS frazil_coupling frazil_mesh_gmsh)
frazil_add_test(NAME test_coupling_closest_point LABEL unit
  SOURCES test_coupling_closest_point.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_mesh_boundary_faces LABEL unit
  SOURCES test_coupling_mesh_boundary_faces.cpp LIBS frazil_coupling frazil_mesh_gmsh)
frazil_add_test(NAME test_coupling_particle_boundaries LABEL unit
  SOURCES test_coupling_particle_boundaries.cpp LIBS frazil_coupling frazil_mesh_gmsh)
frazil_add_test(NAME test_coupling_injection_site LABEL unit
  SOURCES test_coupling_injection_site.cpp LIBS frazil_coupling frazil_mesh_gmsh)
frazil_add_test(NAME test_coupling_injectors LABEL unit
  SOURCES test_coupling_injectors.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_zone_passage LABEL unit
  SOURCES test_coupling_zone_passage.cpp LIBS frazil_coupling frazil_mesh_gmsh)
frazil_add_test(NAME test_coupling_particle_faults LABEL unit
  SOURCES test_coupling_particle_faults.cpp LIBS frazil_coupling)
