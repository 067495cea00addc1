frazil_add_test(NAME test_core_config LABEL unit
  SOURCES test_config_schema.cpp test_config_reader.cpp test_config_overrides.cpp
          test_config_writer.cpp test_suggest.cpp test_toml_text_guard.cpp
          test_config_families.cpp
  LIBS frazil_core)
frazil_add_test(NAME test_core_run_infra LABEL unit
  SOURCES test_atomic_file.cpp test_unfinished_files.cpp test_progress.cpp test_phase_timers.cpp
          test_series_writer.cpp test_results_folder.cpp
  LIBS frazil_core)
frazil_add_test(NAME test_core_expression LABEL unit
  SOURCES test_expression.cpp
  LIBS frazil_core)
