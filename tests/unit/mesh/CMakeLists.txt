frazil_add_test(NAME test_mesh_geometry LABEL unit SOURCES test_geometry.cpp LIBS frazil_mesh)
frazil_add_test(NAME test_mesh_shapes LABEL unit SOURCES test_shapes.cpp LIBS frazil_mesh)
frazil_add_test(NAME test_mesh_quadrature LABEL unit SOURCES test_quadrature.cpp LIBS frazil_mesh)
frazil_add_test(NAME test_mesh_checks LABEL unit SOURCES test_checks.cpp LIBS frazil_mesh)
