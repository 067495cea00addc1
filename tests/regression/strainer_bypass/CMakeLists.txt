frazil_add_test(NAME test_strainer_bypass LABEL regression TIMEOUT 600
  SOURCES test_strainer_bypass.cpp LIBS frazil_render)
target_compile_definitions(test_strainer_bypass PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
