# Bake the version and git hash into the build (frazil --version, case.toml of each run).
# The header is written now (so that it exists) and refreshed at every build by the target
# frazil_version (FrazilVersionStamp.cmake), on which frazil_core depends.
set(FRAZIL_SOURCE_DIR ${CMAKE_SOURCE_DIR})
set(FRAZIL_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/frazil/version.hpp)
include(FrazilVersionStamp)
add_custom_target(frazil_version
  COMMAND ${CMAKE_COMMAND} -DFRAZIL_SOURCE_DIR=${FRAZIL_SOURCE_DIR}
          -DFRAZIL_VERSION_HEADER=${FRAZIL_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/FrazilVersionStamp.cmake
  BYPRODUCTS ${FRAZIL_VERSION_HEADER}
  COMMENT "Stamping the git hash into version.hpp"
  VERBATIM)
