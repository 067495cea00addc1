# libFuzzer targets; built only by the `fuzz` preset (clang, FRAZIL_BUILD_FUZZ=ON):
#   cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_case_reader fuzz_checkpoint_reader
#     fuzz_msh_reader
#   make fuzz       # runs each for 60 s on tests/fuzz/corpus*/ (new inputs go to build/fuzz/corpus*)
# frazil_core and frazil_case_schema carry -fsanitize=fuzzer-no-link in this build (their
# CMakeLists.txt), and toml++ is compiled header-only into frazil_core, so coverage guidance
# and the sanitizers reach the TOML parser, the validator and the writer; frazil_io likewise for
# the checkpoint reader.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FRAZIL_BUILD_FUZZ needs clang (libFuzzer); use the `fuzz` preset")
endif()

add_executable(fuzz_case_reader fuzz_case_reader.cpp)
target_link_libraries(fuzz_case_reader PRIVATE frazil_case_schema frazil_options)
target_compile_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(fuzz_checkpoint_reader fuzz_checkpoint_reader.cpp)
target_link_libraries(fuzz_checkpoint_reader PRIVATE frazil_io frazil_options)
target_compile_options(fuzz_checkpoint_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_checkpoint_reader PRIVATE -fsanitize=fuzzer,address,undefined)

# libFuzzer writes new inputs into the first corpus folder, which must exist.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/corpus ${CMAKE_BINARY_DIR}/corpus_checkpoint)

# The .msh structure check alone, compiled into the target (it needs frazil_core, not Gmsh).
add_executable(fuzz_msh_reader fuzz_msh_reader.cpp ${CMAKE_SOURCE_DIR}/src/mesh_gmsh/msh_precheck.cpp)
target_link_libraries(fuzz_msh_reader PRIVATE frazil_core frazil_options)
target_compile_options(fuzz_msh_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_msh_reader PRIVATE -fsanitize=fuzzer,address,undefined)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/corpus_msh)
