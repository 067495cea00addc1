# Writes the version header with the current git hash. Run at configure time (included from
# FrazilVersion.cmake) and at every build (cmake -P, target frazil_version), so that a binary
# built after new commits reports the commit it was built from, not the one it was configured
# at. configure_file leaves the header untouched when the text is the same, so nothing
# recompiles unless the hash changed. Inputs: FRAZIL_SOURCE_DIR, FRAZIL_VERSION_HEADER,
# PROJECT_VERSION.
set(FRAZIL_GIT_HASH "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${FRAZIL_SOURCE_DIR}/.git)
  # --dirty: a build from a modified tree says so (-dirty suffix).
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12 --match none
                  WORKING_DIRECTORY ${FRAZIL_SOURCE_DIR}
                  OUTPUT_VARIABLE FRAZIL_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET RESULT_VARIABLE git_result)
  if(NOT git_result EQUAL 0)
    set(FRAZIL_GIT_HASH "unknown")
  endif()
endif()
configure_file(${FRAZIL_SOURCE_DIR}/cmake/version.hpp.in ${FRAZIL_VERSION_HEADER} @ONLY)
