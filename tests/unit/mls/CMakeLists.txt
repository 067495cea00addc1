frazil_add_test(NAME test_mls_reproduction LABEL unit
  SOURCES test_mls_reproduction.cpp LIBS frazil_mls)
