frazil_add_test(NAME test_mls_convergence LABEL verification
  SOURCES test_mls_convergence.cpp LIBS frazil_mls)
target_include_directories(test_mls_convergence PRIVATE ${CMAKE_SOURCE_DIR}/tests)
