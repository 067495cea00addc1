// .geo files meshed at run time (mesh_geo): sizes, refinement, quads, 3D, scale and errors.
//
// cylinder_channel.geo: the channel [0, 4] x [0, 2] around a cylinder of radius r = 0.25
// centred at (1, 1), screen x = 3. Its straight patches have exact lengths (far field 4,
// wall.1 8, screen 2). The cylinder patch is a polygon inscribed in the circle: its nodes lie
// on the circle, so the arcs its chords c cut off, 2 r asin(c / 2r), sum to 2 pi r exactly, and
// the fluid area is 8 minus the inscribed polygon, sum r^2 sin(theta) / 2 over its chords
// (gmsh_test_helpers.hpp, inscribed_polygon). The chord deficit 2 pi r - sum c is of order
// h^2 / r, so halving h divides it by about 4.
// pipe.geo (3D, OpenCASCADE): bounds as in test_read_msh.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "gmsh_test_helpers.hpp"
#include "mesh/describe.hpp"
#include "mesh_gmsh/mesh_geo.hpp"

namespace frazil::mesh_gmsh {
namespace {

using mesh::CellType;
using mesh::PatchKind;
using testing::patch_area;
using testing::zone_area;

const std::string kDir = std::string(FRAZIL_TEST_DATA_DIR) + "/msh/";
const std::string kChannel = kDir + "cylinder_channel.geo";
constexpr Real kPi = std::numbers::pi;
constexpr Real kR = 0.25;

GeoMeshOptions from_case() {
  GeoMeshOptions options;
  options.roles_from_case = true;
  return options;
}

// Checks the channel's geometry; returns the chord deficit 2 pi r - (cylinder length).
Real expect_cylinder_channel(const mesh::Mesh& m) {
  EXPECT_EQ(m.dim(), 2);
  EXPECT_EQ(m.patches().size(), 3u);
  for (const mesh::Patch& p : m.patches()) EXPECT_EQ(p.kind, PatchKind::wall) << p.name;
  EXPECT_NEAR(patch_area(m, "far field"), 4.0, 1e-12);
  EXPECT_NEAR(patch_area(m, "wall.1"), 8.0, 1e-12);
  const mesh::FaceZone* screen = m.face_zones().empty() ? nullptr : &m.face_zones()[0];
  EXPECT_TRUE(screen != nullptr && screen->name == "screen" && screen->role.empty());
  if (screen != nullptr) {
    EXPECT_NEAR(zone_area(m, *screen), 2.0, 1e-12);
    for (Index f : screen->faces) EXPECT_LT(f, m.n_internal_faces());
  }
  const testing::InscribedPolygon cylinder =
      testing::inscribed_polygon(m, "cylinder", Vec3(1, 1, 0), kR);
  EXPECT_GT(cylinder.n_chords, 0);
  EXPECT_LT(cylinder.radius_error, 1e-12);
  EXPECT_NEAR(cylinder.arcs, 2.0 * kPi * kR, 1e-12);
  EXPECT_LT(cylinder.chords, 2.0 * kPi * kR);
  EXPECT_NEAR(m.total_volume(), 8.0 - cylinder.triangles, 1e-12);
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_GT(m.cell_volume(c), 0.0);
  return 2.0 * kPi * kR - cylinder.chords;
}

TEST(MeshGeo, CylinderChannelAtTwoSizes) {
  GeoMeshOptions options = from_case();
  options.size = 0.2;
  const mesh::Mesh coarse = mesh_geo(kChannel, options);
  options.size = 0.1;
  const mesh::Mesh fine = mesh_geo(kChannel, options);
  const Real deficit_coarse = expect_cylinder_channel(coarse);
  const Real deficit_fine = expect_cylinder_channel(fine);
  // Cells ~ 1 / h^2 in 2D: about 4 times as many.
  EXPECT_GT(fine.n_cells(), 2 * coarse.n_cells());
  // The chords follow the size: no cylinder edge much longer than h.
  EXPECT_LE(testing::longest_edge(fine, testing::patch_faces(fine, "cylinder")), 0.1 * 1.05);
  EXPECT_LT(deficit_fine, deficit_coarse / 2.0);
}

TEST(MeshGeo, OwnSizesKeptWithoutASize) {
  // The file asks for 0.05 on the cylinder and 0.25 elsewhere.
  const mesh::Mesh m = mesh_geo(kChannel, from_case());
  expect_cylinder_channel(m);
  EXPECT_LE(testing::longest_edge(m, testing::patch_faces(m, "cylinder")), 0.05 * 1.05);
  EXPECT_GT(testing::longest_edge(m, testing::patch_faces(m, "far field")), 0.2);
}

TEST(MeshGeo, EachRefinementSplitsEveryElement) {
  GeoMeshOptions options = from_case();
  options.size = 0.2;
  const mesh::Mesh m0 = mesh_geo(kChannel, options);
  options.refine = 1;
  const mesh::Mesh m1 = mesh_geo(kChannel, options);
  // Each triangle into 4, each boundary edge into 2; the new nodes on the circle.
  EXPECT_EQ(m1.n_cells(), 4 * m0.n_cells());
  for (const mesh::Patch& p : m0.patches()) EXPECT_EQ(m1.find_patch(p.name)->size, 2 * p.size);
  EXPECT_EQ(m1.face_zones()[0].faces.size(), 2 * m0.face_zones()[0].faces.size());
  const Real deficit0 = expect_cylinder_channel(m0);
  const Real deficit1 = expect_cylinder_channel(m1);
  EXPECT_LT(deficit1, deficit0 / 2.0);
}

TEST(MeshGeo, QuadsIn2D) {
  GeoMeshOptions options = from_case();
  options.size = 0.15;
  options.quads = true;
  const mesh::Mesh m = mesh_geo(kChannel, options);
  expect_cylinder_channel(m);
  Index quads = 0;
  for (Index c = 0; c < m.n_cells(); ++c) quads += m.cell_type(c) == CellType::quad ? 1 : 0;
  EXPECT_GT(quads, m.n_cells() / 2);
}

TEST(MeshGeo, PipeIn3DRefined) {
  // pipe.geo: D = 1, L = 1, two cylinders sharing the disk x = 0.4, its own size 0.4.
  const Real R = 0.5, L = 1.0, xf = 0.4;
  const mesh::Mesh m0 = mesh_geo(kDir + "pipe.geo", from_case());
  GeoMeshOptions options = from_case();
  options.refine = 1;
  const mesh::Mesh m = mesh_geo(kDir + "pipe.geo", options);
  EXPECT_EQ(m.dim(), 3);
  // Each tetrahedron into 8, each boundary triangle into 4.
  EXPECT_EQ(m.n_cells(), 8 * m0.n_cells());
  EXPECT_EQ(m.n_boundary_faces(), 4 * m0.n_boundary_faces());
  for (Index c = 0; c < m.n_cells(); ++c) ASSERT_EQ(m.cell_type(c), CellType::tetra);
  ASSERT_EQ(m.patches().size(), 3u);
  for (const char* name : {"inlet", "outlet", "wall_side"}) {
    ASSERT_NE(m.find_patch(name), nullptr) << name;
    EXPECT_EQ(m.find_patch(name)->kind, PatchKind::wall) << name;
  }
  ASSERT_EQ(m.face_zones().size(), 1u);
  const mesh::FaceZone& z = m.face_zones()[0];
  EXPECT_EQ(z.name, "filter");  // no role: the case gives it
  EXPECT_EQ(z.role, "");
  for (Index f : z.faces) {
    ASSERT_LT(f, m.n_internal_faces());
    EXPECT_NEAR(m.face_centroid(f).x(), xf, 1e-12);
  }
  const Real exact = kPi * R * R * L;
  EXPECT_LE(m.total_volume(), exact * (1 + 1e-12));
  EXPECT_LE(exact - m.total_volume(),
            testing::cylinder_gap_bound(m, testing::patch_faces(m, "wall_side"), R));
  EXPECT_LT(exact - m.total_volume(), exact - m0.total_volume());
}

TEST(MeshGeo, ScaleTurnsMillimetresIntoMetres) {
  // cylinder_channel_mm.geo is cylinder_channel.geo drawn in mm; size is in m.
  GeoMeshOptions options = from_case();
  options.scale = 1e-3;
  options.size = 0.2;
  const mesh::Mesh m = mesh_geo(kDir + "cylinder_channel_mm.geo", options);
  expect_cylinder_channel(m);
  EXPECT_LE(testing::longest_edge(m, testing::patch_faces(m, "cylinder")), 0.2 * 1.05);
  // Without a size, the file's own sizes (in mm) are kept.
  options.size.reset();
  expect_cylinder_channel(mesh_geo(kDir + "cylinder_channel_mm.geo", options));
}

TEST(MeshGeo, DescribeShowsAZoneWithoutRole) {
  GeoMeshOptions options = from_case();
  options.size = 0.3;
  const std::string text = mesh::describe_mesh(mesh_geo(kChannel, options));
  EXPECT_NE(text.find("screen: role none (set by the case)"), std::string::npos) << text;
}

// A group whose elements lie apart from the fluid (a line beside the square) makes no patch and no
// zone; the reader lists it with its element count when asked, and the groups on the fluid as
// before.
TEST(MeshGeo, AGroupWithNoFaceOnTheFluidIsListedAsUnplaced) {
  GeoMeshOptions options = from_case();
  std::vector<UnplacedGroup> unplaced;
  options.unplaced = &unplaced;
  const mesh::Mesh m =
      mesh_geo(std::string(FRAZIL_TEST_DATA_DIR) + "/bad/valid/square_stray_group.geo", options);
  ASSERT_EQ(unplaced.size(), 1u);
  EXPECT_EQ(unplaced[0].name, "spare");
  EXPECT_EQ(unplaced[0].elements, 2u);  // a line of 1 m at the points' size 0.5 m
  EXPECT_EQ(m.find_patch("spare"), nullptr);
  ASSERT_NE(m.find_patch("wall"), nullptr);
  EXPECT_EQ(m.find_patch("wall")->size, 4);
  EXPECT_TRUE(m.face_zones().empty());

  std::vector<UnplacedGroup> none;
  options.unplaced = &none;
  mesh_geo(kChannel, options);
  EXPECT_TRUE(none.empty());
}

TEST(MeshGeo, SyntaxErrorNamesTheFileAndTheLine) {
  const std::string path = kDir + "malformed/syntax_error.geo";
  try {
    mesh_geo(path, from_case());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 5);
    EXPECT_NE(std::string(e.what()).find("syntax error"), std::string::npos) << e.what();
  }
  // Gmsh's parser is left in a state to read the next file.
  GeoMeshOptions options = from_case();
  options.size = 0.3;
  expect_cylinder_channel(mesh_geo(kChannel, options));
}

struct BadGeo {
  std::string file;
  GeoMeshOptions options;
  const char* fragment;
};

TEST(MeshGeo, BadInputsAreInputErrorsNamingTheFile) {
  GeoMeshOptions size_zero, size_nan, refine_negative, scale_zero, quads_3d;
  size_zero.size = 0.0;
  size_nan.size = std::nan("");
  refine_negative.refine = -1;
  scale_zero.scale = 0.0;
  quads_3d.quads = true;
  const BadGeo cases[] = {
      {kDir + "missing.geo", {}, "not found"},
      {kDir + "user_groups_v41.msh", {}, "must have the extension .geo"},
      {kChannel, size_zero, "element size must be finite and > 0"},
      {kChannel, size_nan, "element size must be finite and > 0"},
      {kChannel, refine_negative, "number of refinements must be >= 0"},
      {kChannel, scale_zero, "scale factor must be finite and > 0"},
      {kDir + "pipe.geo", quads_3d, "applies to 2D geometries"},
      {kDir + "malformed/curves_only.geo", {}, "no surface or volume"},
  };
  for (const BadGeo& c : cases) {
    SCOPED_TRACE(c.file + " / " + c.fragment);
    try {
      mesh_geo(c.file, c.options);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, c.file);
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
    }
  }
}

TEST(MeshGeo, GmshPrintsNothing) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  GeoMeshOptions options = from_case();
  options.size = 0.3;
  const mesh::Mesh m = mesh_geo(kChannel, options);
  EXPECT_THROW(mesh_geo(kDir + "malformed/syntax_error.geo", options), InputError);
  EXPECT_THROW(mesh_geo(kDir + "malformed/mixed_group.geo", options), InputError);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_GT(m.n_cells(), 0);
}

}  // namespace
}  // namespace frazil::mesh_gmsh
