add_library(frazil_core
  error.cpp
  # expressions of x, y, z, t in case files (muparser)
  expression.cpp
  # case files: schema, reader, resolved values, writer, generated docs
  config_value.cpp
  config_schema.cpp
  config_check.cpp
  config_reader.cpp
  toml_text_guard.cpp
  resolved_config.cpp
  config_writer.cpp
  config_doc.cpp
  suggest.cpp
  # run infrastructure
  atomic_file.cpp
  unfinished_files.cpp
  phase_timers.cpp
  progress.cpp
  results_folder.cpp
  run_log.cpp
  series_writer.cpp
)
target_include_directories(frazil_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
add_dependencies(frazil_core frazil_version)  # generated/frazil/version.hpp
target_link_libraries(frazil_core
  PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog OpenMP::OpenMP_CXX
  PRIVATE frazil_options)
# muparser stays private: only expression.cpp includes it, behind a pimpl.
target_link_libraries(frazil_core PRIVATE muparser::muparser)

# toml++ stays private: only config_reader.cpp parses TOML, modules never see it.
if(FRAZIL_BUILD_FUZZ)
  # The fuzz preset compiles toml++ header-only inside frazil_core so that libFuzzer's coverage
  # instrumentation and the sanitizers also reach the TOML parser (tests/fuzz/).
  get_target_property(_toml_includes tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(frazil_core SYSTEM PRIVATE ${_toml_includes})
  target_compile_definitions(frazil_core PRIVATE TOML_HEADER_ONLY=1)
  target_compile_options(frazil_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(frazil_core INTERFACE -fsanitize=address,undefined)
else()
  target_link_libraries(frazil_core PRIVATE tomlplusplus::tomlplusplus)
endif()
