// The .msh structure check (src/mesh_gmsh/msh_precheck.hpp) and what read_msh does after it:
// the unit square written by Gmsh in 4.1 and 2.2, ASCII and binary, gives the same mesh in all
// four (2.2 binary included); every valid file of the test data passes the check; and one-byte
// changes of the four files are either read or refused with an InputError naming the file,
// never a crash, a hang or another exception.
//
// Data: tests/data/bad/valid/square_*.msh (tests/data/bad/README.md); the messages of each
// class of malformed file are checked by the bad-input catalogue (tests/data/bad/catalogue.tsv).

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "gmsh_test_helpers.hpp"
#include "mesh_gmsh/msh_precheck.hpp"
#include "mesh_gmsh/read_msh.hpp"

namespace frazil::mesh_gmsh {
namespace {

namespace fs = std::filesystem;

const fs::path kSquares = fs::path(FRAZIL_TEST_DATA_DIR) / "bad" / "valid";
constexpr const char* kFormats[] = {"square_v41.msh", "square_v41_bin.msh", "square_v22.msh",
                                    "square_v22_bin.msh"};

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(MshPrecheck, TheFourFormatsGiveTheSameMesh) {
  const mesh::Mesh reference = read_msh(kSquares / kFormats[0]);
  EXPECT_EQ(reference.n_cells(), 4);
  EXPECT_EQ(reference.patches().size(), 3u);
  for (const char* file : kFormats) {
    SCOPED_TRACE(file);
    testing::expect_same_mesh(read_msh(kSquares / file), reference);
  }
}

TEST(MshPrecheck, EveryValidTestMeshPasses) {
  std::size_t n = 0;
  for (const fs::path& dir : {fs::path(FRAZIL_TEST_DATA_DIR) / "msh", kSquares,
                              fs::path(FRAZIL_SOURCE_DIR) / "tests" / "fuzz" / "corpus_msh"}) {
    for (const auto& item : fs::directory_iterator(dir)) {
      const fs::path file = item.path();
      if (file.extension() != ".msh" || file.filename().string().rfind("bad_", 0) == 0) continue;
      EXPECT_NO_THROW(precheck_msh_file(file)) << file;
      ++n;
    }
  }
  EXPECT_GE(n, 20u);
}

TEST(MshPrecheck, ErrorsNameTheSourceAndAnAsciiLocationInsideTheFile) {
  try {
    precheck_msh("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n", "x.msh");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "x.msh");
    EXPECT_EQ(e.where().line, 6);  // the end of the data, after the last line end
    EXPECT_EQ(e.where().column, 1);
    EXPECT_EQ(e.message(),
              "truncated file: it ends inside $Nodes, before the entity dimension "
              "of node block 1 of 1");
  }
  try {
    precheck_msh("$MeshFormat", "x.msh");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 0) << "the file has no line 2";
    EXPECT_NE(e.message().find("truncated file"), std::string::npos) << e.what();
  }
}

// Bytes of each format replaced by a digit, a letter, a line end or a byte no text holds: every
// `stride`-th byte with one of the four in turn, or (stride 1) each byte with all four.
void expect_changes_read_or_refused(std::size_t stride) {
  const fs::path changed =
      fs::temp_directory_path() / ("frazil_changed_" + std::to_string(::getpid()) + ".msh");
  std::size_t read = 0, refused = 0;
  constexpr char kReplacements[] = {'7', 'x', '\n', '\xff'};
  for (const char* name : kFormats) {
    const std::string original = bytes_of(kSquares / name);
    for (std::size_t at = 0; at < original.size(); at += stride) {
      for (std::size_t k = 0; k < 4; ++k) {
        if (stride > 1 && k != (at / stride) % 4) continue;
        const char c = kReplacements[k];
        if (original[at] == c) continue;
        std::string bytes = original;
        bytes[at] = c;
        std::ofstream(changed, std::ios::binary) << bytes;
        try {
          (void)read_msh(changed);
          ++read;
        } catch (const InputError& e) {
          ++refused;
          ASSERT_EQ(e.where().file, changed.string()) << name << " byte " << at << ": " << e.what();
        } catch (const std::exception& e) {
          FAIL() << name << " byte " << at << " = " << int(c)
                 << ": not an InputError: " << e.what();
        }
      }
    }
  }
  fs::remove(changed);
  EXPECT_GT(read, 0u);
  EXPECT_GT(refused, read);
}

TEST(MshPrecheck, OneByteChangesAreReadOrRefused) {
  expect_changes_read_or_refused(7);
}

// All 13 000 one-byte changes (about 2 minutes):
//   build/release/tests/unit/mesh_gmsh/test_mesh_gmsh_read --gtest_also_run_disabled_tests
//     --gtest_filter='*EveryOneByteChange*'
TEST(MshPrecheck, DISABLED_EveryOneByteChangeIsReadOrRefused) {
  expect_changes_read_or_refused(1);
}

}  // namespace
}  // namespace frazil::mesh_gmsh
