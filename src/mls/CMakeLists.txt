add_library(frazil_mls
  kernel.cpp
  polynomial_basis.cpp
  shape_functions.cpp
)
target_link_libraries(frazil_mls PUBLIC frazil_core PRIVATE frazil_options)
