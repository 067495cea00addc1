// Reading .msh files: the same channel in three formats gives the same mesh; patches and the
// filter zone from physical groups (naming convention and explicit mapping); hexahedra and
// prisms; each class of malformed file gives its error naming the file.
//
// Data: tests/data/msh/*.geo and their .msh files written by the gmsh 4.8 command line (the
// commands are at the top of each .geo), tests/data/msh/malformed/README.md and
// tests/data/bad/README.md.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "gmsh_test_helpers.hpp"
#include "mesh_gmsh/read_msh.hpp"

namespace frazil::mesh_gmsh {
namespace {

using mesh::CellType;
using mesh::ParticleInteraction;
using mesh::PatchKind;
using testing::expect_same_mesh;
using testing::patch_area;
using testing::zone_area;

const std::string kDir = std::string(FRAZIL_TEST_DATA_DIR) + "/msh/";

// channel.geo: [0, 2] x [0, 1], filter at x = 1, groups inlet, outlet, wall, filter, fluid.
void expect_channel(const mesh::Mesh& m) {
  EXPECT_EQ(m.dim(), 2);
  EXPECT_NEAR(m.total_volume(), 2.0, 1e-12);
  ASSERT_EQ(m.patches().size(), 3u);
  const mesh::Patch* inlet = m.find_patch("inlet");
  const mesh::Patch* outlet = m.find_patch("outlet");
  const mesh::Patch* wall = m.find_patch("wall");
  ASSERT_TRUE(inlet && outlet && wall);
  EXPECT_EQ(inlet->kind, PatchKind::inlet);
  EXPECT_EQ(inlet->interaction, ParticleInteraction::escape);
  EXPECT_EQ(outlet->kind, PatchKind::outlet);
  EXPECT_EQ(wall->kind, PatchKind::wall);
  EXPECT_EQ(wall->interaction, ParticleInteraction::block);
  EXPECT_NEAR(patch_area(m, "inlet"), 1.0, 1e-12);
  EXPECT_NEAR(patch_area(m, "wall"), 4.0, 1e-12);
  const mesh::FaceZone* z = m.find_zone("filter");
  ASSERT_NE(z, nullptr);
  EXPECT_EQ(z->name, "filter");
  EXPECT_NEAR(zone_area(m, *z), 1.0, 1e-12);
  for (Index f : z->faces) {
    ASSERT_LT(f, m.n_internal_faces());
    EXPECT_NEAR(m.face_centroid(f).x(), 1.0, 1e-12);
  }
}

TEST(GroupSpec, NamingConventionAndOverride) {
  EXPECT_EQ(conventional_spec("Inlet_left")->kind, PatchKind::inlet);
  EXPECT_EQ(conventional_spec("Inlet_left")->interaction, ParticleInteraction::escape);
  EXPECT_EQ(conventional_spec("outlet")->kind, PatchKind::outlet);
  EXPECT_EQ(conventional_spec("WALLS")->kind, PatchKind::wall);
  EXPECT_EQ(conventional_spec("WALLS")->interaction, ParticleInteraction::block);
  EXPECT_EQ(conventional_spec("symmetry_z")->kind, PatchKind::symmetry);
  EXPECT_FALSE(conventional_spec("symmetry_z")->is_zone());
  EXPECT_EQ(conventional_spec("filter")->zone_role, "filter");
  EXPECT_FALSE(conventional_spec("side").has_value());
  EXPECT_FALSE(conventional_spec("in").has_value());
  GroupMap mapping{{"wall_hot", {PatchKind::wall, ParticleInteraction::stick, ""}}};
  EXPECT_EQ(resolve_spec(mapping, "wall_hot")->interaction, ParticleInteraction::stick);
  EXPECT_EQ(resolve_spec(mapping, "wall_cold")->interaction, ParticleInteraction::block);
}

TEST(ReadMsh, ChannelV41Ascii) {
  expect_channel(read_msh(kDir + "channel_v41.msh"));
}

TEST(ReadMsh, ThreeFormatsGiveTheSameMesh) {
  const mesh::Mesh a = read_msh(kDir + "channel_v41.msh");
  const mesh::Mesh b = read_msh(kDir + "channel_v41_bin.msh");
  const mesh::Mesh c = read_msh(kDir + "channel_v22.msh");
  expect_channel(b);
  expect_channel(c);
  expect_same_mesh(a, b);
  expect_same_mesh(a, c);
}

TEST(ReadMsh, HexahedraAndPrisms) {
  const mesh::Mesh m = read_msh(kDir + "box_hex_prism.msh");
  EXPECT_EQ(m.dim(), 3);
  Index hexes = 0, wedges = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    hexes += m.cell_type(c) == CellType::hexahedron ? 1 : 0;
    wedges += m.cell_type(c) == CellType::wedge ? 1 : 0;
  }
  // Base: the transfinite half has 2 x 2 quads, two layers; the other half is triangulated.
  EXPECT_EQ(hexes, 8);
  EXPECT_GT(wedges, 0);
  EXPECT_EQ(hexes + wedges, m.n_cells());
  EXPECT_NEAR(m.total_volume(), 0.5, 1e-12);
  EXPECT_NEAR(patch_area(m, "inlet"), 0.5, 1e-12);
  EXPECT_NEAR(patch_area(m, "outlet"), 0.5, 1e-12);
  EXPECT_NEAR(patch_area(m, "wall"), 3.0, 1e-12);
  for (Index c = 0; c < m.n_cells(); ++c) ASSERT_GT(m.cell_volume(c), 0.0);
}

TEST(ReadMsh, ClockwiseSurfaceIsReoriented) {
  // Gmsh writes the cells of a surface with normal -z clockwise; frazil wants them
  // counter-clockwise (positive areas), and the mesh is the same channel.
  const mesh::Mesh m = read_msh(kDir + "channel_cw.msh");
  expect_channel(m);
  for (Index c = 0; c < m.n_cells(); ++c) ASSERT_GT(m.cell_volume(c), 0.0);
}

TEST(ReadMsh, InvertedCellsAreReoriented) {
  // Hand-written v2.2 files: the unit tetrahedron listed as nodes 1 3 2 4 and the unit cube
  // listed top face first, both with negative Gmsh orientation.
  const mesh::Mesh tet = read_msh(kDir + "inverted_tet.msh");
  ASSERT_EQ(tet.n_cells(), 1);
  EXPECT_EQ(tet.cell_type(0), CellType::tetra);
  EXPECT_NEAR(tet.cell_volume(0), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(patch_area(tet, "wall"), 1.5 + 0.5 * std::sqrt(3.0), 1e-14);
  const mesh::Mesh hex = read_msh(kDir + "inverted_hex.msh");
  ASSERT_EQ(hex.n_cells(), 1);
  EXPECT_EQ(hex.cell_type(0), CellType::hexahedron);
  EXPECT_NEAR(hex.cell_volume(0), 1.0, 1e-14);
  EXPECT_NEAR(patch_area(hex, "wall"), 6.0, 1e-14);
}

TEST(ReadMsh, PipeTwoVolumesShareTheFilter) {
  // pipe.geo: D = 1, L = 1, two cylinders in one "fluid" group sharing the disk x = 0.4.
  const mesh::Mesh m = read_msh(kDir + "pipe.msh");
  const Real R = 0.5, L = 1.0, xf = 0.4;
  EXPECT_EQ(m.dim(), 3);
  ASSERT_EQ(m.patches().size(), 3u);
  EXPECT_EQ(m.find_patch("inlet")->kind, PatchKind::inlet);
  EXPECT_EQ(m.find_patch("outlet")->kind, PatchKind::outlet);
  EXPECT_EQ(m.find_patch("wall_side")->kind, PatchKind::wall);
  const mesh::FaceZone* z = m.find_zone("filter");
  ASSERT_NE(z, nullptr);
  ASSERT_FALSE(z->faces.empty());
  for (Index f : z->faces) {
    ASSERT_LT(f, m.n_internal_faces());
    EXPECT_NEAR(m.face_centroid(f).x(), xf, 1e-12);
    EXPECT_LT((m.cell_centroid(m.owner(f)).x() - xf) * (m.cell_centroid(m.neighbour(f)).x() - xf),
              0.0);
  }
  // Chord-error bounds as in test_generate.cpp.
  const Real pi = 3.14159265358979323846;
  const Real exact = pi * R * R * L;
  EXPECT_LE(m.total_volume(), exact * (1 + 1e-12));
  EXPECT_LE(exact - m.total_volume(),
            testing::cylinder_gap_bound(m, testing::patch_faces(m, "wall_side"), R));
  const Real disk = pi * R * R;
  EXPECT_LE(zone_area(m, *z), disk * (1 + 1e-12));
  EXPECT_LE(disk - zone_area(m, *z), testing::disk_gap_bound(m, z->faces, R));
}

TEST(ReadMsh, MappingOverridesTheConvention) {
  MshReadOptions options;
  options.groups["side"] = {PatchKind::symmetry, ParticleInteraction::stick, ""};
  options.groups["inlet"] = {PatchKind::outlet, ParticleInteraction::escape, ""};
  const mesh::Mesh m = read_msh(kDir + "malformed/unknown_group.msh", options);
  ASSERT_NE(m.find_patch("side"), nullptr);
  EXPECT_EQ(m.find_patch("side")->kind, PatchKind::symmetry);
  EXPECT_EQ(m.find_patch("side")->interaction, ParticleInteraction::stick);
  EXPECT_EQ(m.find_patch("inlet")->kind, PatchKind::outlet);
  EXPECT_NEAR(patch_area(m, "side"), 4.0, 1e-12);
}

TEST(ReadMsh, FluidRegionByName) {
  MshReadOptions options;
  options.fluid_region = "fluid";
  expect_channel(read_msh(kDir + "channel_v41.msh", options));
  options.fluid_region = "solid";
  try {
    read_msh(kDir + "channel_v41.msh", options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no physical group 'solid'"), std::string::npos)
        << e.what();
  }
}

TEST(ReadMsh, ReadingPrintsNothing) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const mesh::Mesh m = read_msh(kDir + "channel_v22.msh");
  EXPECT_THROW(
      read_msh(std::string(FRAZIL_TEST_DATA_DIR) + "/bad/msh_v41_ascii_channel_truncated.msh"),
      InputError);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_GT(m.n_cells(), 0);
}

// Every prefix of a valid file (cut every 53 bytes, in all three formats) is rejected.
TEST(ReadMsh, EveryTruncationIsAnInputError) {
  const std::filesystem::path cut = std::filesystem::temp_directory_path() /
                                    ("frazil_truncated_" + std::to_string(::getpid()) + ".msh");
  for (const char* name : {"channel_v41.msh", "channel_v41_bin.msh", "channel_v22.msh"}) {
    std::ifstream in(kDir + name, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(data.size(), 1000u);
    for (std::size_t n = 0; n < data.size() - 1; n += 53) {
      {
        std::ofstream out(cut, std::ios::binary);
        out.write(data.data(), static_cast<std::streamsize>(n));
      }
      EXPECT_THROW(read_msh(cut), InputError) << name << " cut at " << n << " bytes";
    }
  }
  std::filesystem::remove(cut);
}

struct Malformed {
  std::string file;  // under tests/data/
  const char* fragment;
};

// One test for the whole table: each CTest entry is a process, and loading Gmsh's ~90 shared
// libraries costs more than reading all these files. The files that are malformed as files are
// entries of the bad-input catalogue too (tests/data/bad/, run through `frazil mesh`); the
// others break the naming convention of the physical groups, which only the reader applies.
TEST(ReadMalformed, EachErrorNamesTheFileAndTheProblem) {
  const std::string bad = std::string(FRAZIL_TEST_DATA_DIR) + "/bad/";
  const std::string malformed = kDir + "malformed/";
  const Malformed cases[] = {
      Malformed{malformed + "missing.msh", "not found"},
      Malformed{bad + "msh_garbage_header.msh", "first line is not '$MeshFormat'"},
      Malformed{bad + "msh_version_3_0.msh", "unsupported .msh format version 3.0"},
      Malformed{bad + "msh_v41_ascii_channel_truncated.msh", "truncated file"},
      Malformed{bad + "msh_v41_binary_channel_truncated_end.msh", "truncated file"},
      Malformed{bad + "msh_v41_ascii_channel_node_out_of_range.msh",
                "element 1 refers to node 999, which is not in $Nodes"},
      Malformed{malformed + "no_physical_group.msh",
                "of entity (dimension 2, tag 2) is in no physical group"},
      Malformed{malformed + "second_order.msh", "'Triangle 6' (Gmsh element type 9)"},
      Malformed{bad + "msh_points_only.msh", "no 2D or 3D elements"},
      Malformed{malformed + "unknown_group.msh", "physical group 'side'"},
      Malformed{malformed + "patch_inside.msh", "patch group 'wall_mid' has an internal face"},
      Malformed{malformed + "two_groups.msh", "is in the physical groups 'inlet' and 'wall'"},
      Malformed{malformed + "filter_on_boundary.msh",
                "face zone group 'filter' has a face on the boundary"}};
  for (const Malformed& c : cases) {
    const std::string& path = c.file;
    SCOPED_TRACE(path);
    try {
      read_msh(path);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(c.fragment), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace frazil::mesh_gmsh
