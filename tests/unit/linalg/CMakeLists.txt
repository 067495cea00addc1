frazil_add_test(NAME test_linalg_solvers LABEL unit
  SOURCES test_csr_matrix.cpp test_linear_solvers.cpp
  LIBS frazil_linalg)
