# The command line and the case set-up. frazil_app_lib holds everything but main(), so tests
# link the same commands the executable runs.

# The case schema alone (every section, src/app/schema/*.cpp): depends on frazil_core only, so
# the case-reader fuzzer (tests/fuzz) links it without the physics modules.
file(GLOB FRAZIL_SCHEMA_SECTIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schema/*.cpp)
add_library(frazil_case_schema case_schema.cpp ${FRAZIL_SCHEMA_SECTIONS})
target_link_libraries(frazil_case_schema PUBLIC frazil_core PRIVATE frazil_options)
# GCC 12 under -fsanitize=address reports a false -Wmaybe-uninitialized inside the std::variant
# temporaries that carry the declared default values (libstdc++ variant move; known GCC issue).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(frazil_case_schema PRIVATE -Wno-maybe-uninitialized)
endif()

add_library(frazil_app_lib
  run_settings.cpp
  runner_registry.cpp
  runners.cpp
  runners/coupled.cpp
  runners/coupled_checkpoint.cpp
  runners/coupled_records.cpp
  runners/coupled_any_mesh_checkpoint.cpp
  runners/filter.cpp
  runners/fluid.cpp
  runners/fluid_checkpoint.cpp
  runners/last_good_state.cpp
  runners/snapshot_output.cpp
  runners/deposit_map_output.cpp
  runners/monitor_recorder.cpp
  setup/case_expressions.cpp
  setup/mesh_setup.cpp
  setup/boundary_setup.cpp
  setup/fluid_setup.cpp
  setup/particle_setup.cpp
  setup/coupled_setup.cpp
  report/resolved_case.cpp
  report/clogging_report.cpp
  report/report_document.cpp
  report/report_html.cpp
  report/report_markdown.cpp
  monitors/monitor.cpp
  monitors/sampled_fields.cpp
  monitors/series_monitors.cpp
  monitors/line_monitor.cpp
  monitors/valve_monitor.cpp
  monitors/monitor_factory.cpp
  monitors/deposit_monitor.cpp
  monitors/passage_monitor.cpp
  monitors/size_class_columns.cpp
  cli.cpp
  interrupt.cpp
  commands/common.cpp
  commands/run_command.cpp
  commands/check_command.cpp
  commands/schema_command.cpp
  commands/mesh_command.cpp
  commands/plot_command.cpp
  commands/report_command.cpp
  commands/compare_command.cpp
)
target_link_libraries(frazil_app_lib PUBLIC frazil_case_schema frazil_core CLI11::CLI11
                                      PRIVATE frazil_options)
add_dependencies(frazil_app_lib frazil_version)  # cli.cpp and run_command.cpp print the hash
# Every module library that exists in this build (runners use them). OFF builds the app from
# core alone, e.g. to work on the command line while a module does not compile.
option(FRAZIL_APP_LINK_MODULES "Link frazil_app_lib with every module library present" ON)
if(FRAZIL_APP_LINK_MODULES)
  foreach(module IN LISTS FRAZIL_MODULES)  # the top-level list, in dependency order
    if(NOT module MATCHES "^(core|app)$" AND TARGET frazil_${module})
      target_link_libraries(frazil_app_lib PUBLIC frazil_${module})
    endif()
  endforeach()
endif()
if(FRAZIL_BUILD_FUZZ)  # coverage instrumentation for libFuzzer (tests/fuzz)
  target_compile_options(frazil_case_schema PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endif()

add_executable(frazil main.cpp)
target_link_libraries(frazil PRIVATE frazil_app_lib frazil_options)
