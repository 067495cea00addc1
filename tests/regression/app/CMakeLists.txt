frazil_add_test(NAME test_app_pump_curve_filter LABEL regression TIMEOUT 300
  SOURCES test_pump_curve_filter.cpp LIBS frazil_coupling)
# The clogging report of a short run opened in headless Chromium (about 10 s, most of it the
# browser's start).
frazil_add_test(NAME test_app_report_in_browser LABEL regression TIMEOUT 120
  SOURCES test_report_in_browser.cpp LIBS frazil_app_lib)
# cli_harness.hpp's run_executable needs the executable's path, though the run is in-process.
target_compile_definitions(test_app_report_in_browser PRIVATE
  FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
