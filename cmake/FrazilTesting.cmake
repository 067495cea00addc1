# frazil_add_test(NAME <name> LABEL <unit|verification|regression> SOURCES ... LIBS ...)
# One GoogleTest executable; each TEST becomes its own CTest entry carrying the label.
function(frazil_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main frazil_options)
  target_include_directories(${T_NAME} PRIVATE ${CMAKE_SOURCE_DIR}/tests)  # tests/common/*.hpp
  target_compile_definitions(${T_NAME} PRIVATE
    FRAZIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FRAZIL_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 120)
endfunction()
