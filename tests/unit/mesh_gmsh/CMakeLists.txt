frazil_add_test(NAME test_mesh_gmsh_generate LABEL unit SOURCES test_generate.cpp
                LIBS frazil_mesh_gmsh)
frazil_add_test(NAME test_mesh_gmsh_read LABEL unit SOURCES test_read_msh.cpp test_msh_precheck.cpp
                LIBS frazil_mesh_gmsh)
frazil_add_test(NAME test_mesh_gmsh_user_groups LABEL unit SOURCES test_user_groups.cpp
                LIBS frazil_mesh_gmsh)
frazil_add_test(NAME test_mesh_gmsh_geo LABEL unit SOURCES test_mesh_geo.cpp LIBS frazil_mesh_gmsh)
frazil_add_test(NAME test_mesh_gmsh_list_groups LABEL unit SOURCES test_list_groups.cpp
                LIBS frazil_mesh_gmsh)
