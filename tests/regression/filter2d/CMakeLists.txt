frazil_add_test(NAME test_filter2d_short LABEL regression TIMEOUT 300
  SOURCES test_filter2d_short.cpp LIBS frazil_coupling)
frazil_add_test(NAME test_filter2d_paper_short LABEL regression TIMEOUT 300
  SOURCES test_filter2d_paper_short.cpp LIBS frazil_coupling)
