frazil_add_test(NAME test_coupling_closures LABEL unit
  SOURCES test_coupling_closures.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_deposition LABEL unit
  SOURCES test_coupling_deposition.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_injection LABEL unit
  SOURCES test_coupling_injection.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_coupling_exchange LABEL unit
  SOURCES test_coupling_exchange.cpp LIBS frazil_coupling)
