add_library(frazil_mls
  kernel.cpp
  mls_operator.cpp
  point_index.cpp
  polynomial_basis.cpp
  shape_functions.cpp
  stencil.cpp
)
target_link_libraries(frazil_mls PUBLIC frazil_core PRIVATE nanoflann::nanoflann frazil_options)
