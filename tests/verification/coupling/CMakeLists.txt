frazil_add_test(NAME test_coupling_ergun LABEL verification
  SOURCES test_coupling_ergun.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_balance LABEL verification
  SOURCES test_coupling_balance.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_hindered_settling LABEL verification
  SOURCES test_coupling_hindered_settling.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_paper_deposit LABEL verification
  SOURCES test_coupling_paper_deposit.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_tet_pipe LABEL verification
  SOURCES test_coupling_tet_pipe.cpp LIBS frazil_coupling frazil_mesh_gmsh)
