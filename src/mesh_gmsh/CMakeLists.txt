add_library(frazil_mesh_gmsh
  group_spec.cpp
  size_field.cpp
  session.cpp
  element_types.cpp
  element_measure.cpp
  point_cells.cpp
  model_to_mesh.cpp
  channel_2d.cpp
  pipe_3d.cpp
  msh_precheck.cpp
  read_msh.cpp
  mesh_geo.cpp
  list_groups.cpp
)
target_link_libraries(frazil_mesh_gmsh PUBLIC frazil_mesh PRIVATE gmsh::gmsh frazil_options)
