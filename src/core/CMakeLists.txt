add_library(frazil_core
  error.cpp
)
target_include_directories(frazil_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(frazil_core
  PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
  PRIVATE frazil_options)
