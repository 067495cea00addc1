// libFuzzer target: arbitrary bytes as a Gmsh .msh file, through the structure check that
// read_msh runs before Gmsh's reader (src/mesh_gmsh/msh_precheck.hpp; 4.1 and 2.2, ASCII and
// binary).
//
// Contract under test: precheck_msh either accepts the bytes or throws InputError naming the
// file, at a line and column inside it for an ASCII file; any other exception, a crash, a
// sanitizer report or a hang is a bug. Gmsh itself is not run here: it is a large
// uninstrumented shared library with global state, slow to start for each input, and the
// check exists because it may abort or loop on malformed files. What Gmsh does with the files
// the check accepts is tested by ReadMsh.EveryMutationIsReadOrRefused
// (tests/unit/mesh_gmsh/test_msh_precheck.cpp).
//
// Build and run (clang):  cmake --preset fuzz && cmake --build --preset fuzz --target
//   fuzz_msh_reader && make fuzz
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "mesh_gmsh/msh_precheck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.msh";
  try {
    frazil::mesh_gmsh::precheck_msh(bytes, source);
  } catch (const frazil::InputError& error) {
    const frazil::SourceLocation& where = error.where();
    if (where.file != source) std::abort();
    const auto lines = 1 + std::count(bytes.begin(), bytes.end(), '\n');
    if (where.line < 0 || where.line > lines || where.column < 0) std::abort();
    if (where.column > 0 && where.line == 0) std::abort();
  }
  return 0;
}
