frazil_add_test(NAME test_app_cases LABEL unit
  SOURCES test_case_schema.cpp test_case_format_doc.cpp
  LIBS frazil_app_lib)
frazil_add_test(NAME test_app_cli LABEL unit
  SOURCES test_cli_exit_codes.cpp test_run_command.cpp test_mesh_plot_commands.cpp
          test_filter_runner.cpp
  LIBS frazil_app_lib)
# The CLI tests also run the built executable, as a user would.
add_dependencies(test_app_cli frazil)
target_compile_definitions(test_app_cli PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
frazil_add_test(NAME test_app_fluid_runners LABEL unit
  SOURCES test_fluid_runners.cpp
  LIBS frazil_app_lib)
add_dependencies(test_app_fluid_runners frazil)
target_compile_definitions(test_app_fluid_runners PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
# The runner with PETSc's solvers: MPI needs the sanitizer options of mpi_sanitizer_options.cpp.
frazil_add_test(NAME test_app_fluid_runner_amg LABEL unit
  SOURCES test_fluid_runner_amg.cpp ${CMAKE_SOURCE_DIR}/tests/common/mpi_sanitizer_options.cpp
  LIBS frazil_app_lib)
target_compile_definitions(test_app_fluid_runner_amg PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
# The cylinder benchmark (cases/cylinder/) on its coarsest mesh.
frazil_add_test(NAME test_app_cylinder_case LABEL unit
  SOURCES test_cylinder_case.cpp
  LIBS frazil_app_lib)
# cli_harness.hpp's run_executable needs the executable's path, though these tests run in-process.
target_compile_definitions(test_app_cylinder_case PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
frazil_add_test(NAME test_app_filter_medium LABEL unit
  SOURCES test_filter_medium.cpp
  LIBS frazil_app_lib)
add_dependencies(test_app_filter_medium frazil)
target_compile_definitions(test_app_filter_medium PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
frazil_add_test(NAME test_app_fluid_restart LABEL unit
  SOURCES test_fluid_restart.cpp
  LIBS frazil_app_lib)
# One test stops the built executable with SIGTERM.
add_dependencies(test_app_fluid_restart frazil)
target_compile_definitions(test_app_fluid_restart PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
frazil_add_test(NAME test_app_coupled_restart LABEL unit
  SOURCES test_coupled_restart.cpp
  LIBS frazil_app_lib)
# One test stops the built executable with SIGTERM.
add_dependencies(test_app_coupled_restart frazil)
target_compile_definitions(test_app_coupled_restart PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
frazil_add_test(NAME test_app_divergence_stop LABEL unit
  SOURCES test_divergence_stop.cpp
  LIBS frazil_app_lib)
target_compile_definitions(test_app_divergence_stop PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
frazil_add_test(NAME test_app_coupled_any_mesh LABEL unit
  SOURCES test_coupled_any_mesh.cpp
  LIBS frazil_app_lib)
target_compile_definitions(test_app_coupled_any_mesh PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
frazil_add_test(NAME test_app_valve_case LABEL unit
  SOURCES test_valve_case.cpp
  LIBS frazil_app_lib)
# restart_harness.hpp can spawn the executable.
target_compile_definitions(test_app_valve_case PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
# The bad-input catalogue (tests/data/bad/): each entry runs the built executable.
frazil_add_test(NAME test_app_bad_input_catalogue LABEL unit
  SOURCES test_app_bad_input_catalogue.cpp
  LIBS frazil_app_lib)
add_dependencies(test_app_bad_input_catalogue frazil)
target_compile_definitions(test_app_bad_input_catalogue PRIVATE
  FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
# Two signals to the built executable during a run.
frazil_add_test(NAME test_app_second_signal LABEL unit
  SOURCES test_app_second_signal.cpp
  LIBS frazil_app_lib frazil_io)
add_dependencies(test_app_second_signal frazil)
target_compile_definitions(test_app_second_signal PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
# `frazil plot` on a short real run (short_filter_run.hpp).
frazil_add_test(NAME test_app_plot_command LABEL unit
  SOURCES test_plot_command.cpp
  LIBS frazil_app_lib)
target_compile_definitions(test_app_plot_command PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
# The parts of `frazil report`, on a short real run (short_filter_run.hpp) and on monitor files.
frazil_add_test(NAME test_app_report_command LABEL unit
  SOURCES test_report_command.cpp
  LIBS frazil_app_lib)
target_compile_definitions(test_app_report_command PRIVATE FRAZIL_EXECUTABLE="$<TARGET_FILE:frazil>")
# The deposit thickness map of a filter zone and its figure, on deposits built by hand.
frazil_add_test(NAME test_app_deposit_map LABEL unit
  SOURCES test_deposit_map.cpp
  LIBS frazil_app_lib)
