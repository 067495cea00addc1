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

# Ruth's law on a cake growing at constant flow: the coupled solver on any mesh
# (tests/data/cases/cake_filtration/case.toml), about 15 s per test (each runs the case).
frazil_add_test(NAME test_coupling_cake_filtration LABEL verification
  SOURCES test_coupling_cake_filtration.cpp LIBS frazil_app_lib)
