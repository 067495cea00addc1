frazil_add_test(NAME test_app_pump_curve_filter LABEL regression TIMEOUT 300
  SOURCES test_pump_curve_filter.cpp LIBS frazil_coupling)
