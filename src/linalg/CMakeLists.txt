add_library(frazil_linalg
  csr_matrix.cpp
  linear_solver.cpp
  eigen_solvers.cpp
)
target_link_libraries(frazil_linalg PUBLIC frazil_core PRIVATE frazil_options)
