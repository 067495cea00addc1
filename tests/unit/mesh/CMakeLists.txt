frazil_add_test(NAME test_mesh_geometry LABEL unit SOURCES test_geometry.cpp LIBS frazil_mesh)
