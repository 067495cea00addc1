cmake_minimum_required(VERSION 3.25)
project(frazil VERSION 0.1.0 LANGUAGES CXX)

# frazil: Euler-Lagrange simulation of dense ice-particle flows with clogging.
# Each folder of src/ is one library; dependencies point down only
# (core <- mesh <- mls <- fluid, core <- particles, fluid + particles <- coupling,
#  everything <- io <- render <- app). See docs/architecture.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FRAZIL_WERROR "Treat compiler warnings as errors" OFF)
option(FRAZIL_BUILD_TESTS "Build the tests" ON)
option(FRAZIL_BUILD_BENCH "Build the benchmarks" ON)
option(FRAZIL_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(FRAZIL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FrazilWarnings)
include(FrazilDependencies)
include(FrazilVersion)

# Modules in dependency order. A module joins the build once its folder has a CMakeLists.txt.
set(FRAZIL_MODULES core mesh mesh_gmsh mls linalg fluid particles coupling io render app)
foreach(module IN LISTS FRAZIL_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

if(FRAZIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRAZIL_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
