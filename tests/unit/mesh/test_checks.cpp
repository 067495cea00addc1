// Load checks: malformed topology is rejected with an InputError that names the culprit and
// what is wrong; good meshes report their adjacency, cell types and quality correctly.

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mesh/describe.hpp"
#include "mesh/mesh.hpp"
#include "mesh_test_helpers.hpp"

namespace frazil::mesh {
namespace {

struct Topology {
  int dim = 2;
  std::vector<Vec3> points;
  std::vector<std::vector<Index>> faces;
  std::vector<Index> owner;
  std::vector<Index> neighbour;
  std::vector<Patch> patches;
  std::vector<FaceZone> zones;
  Mesh build() const {
    return Mesh::from_topology(dim, points, faces, owner, neighbour, patches, zones);
  }
};

Patch walls(Index start, Index size) {
  return {"walls", PatchKind::wall, ParticleInteraction::block, start, size};
}

// Two unit squares side by side: cells 0 = [0,1]x[0,1], 1 = [1,2]x[0,1].
//  3---4---5
//  | 0 | 1 |
//  0---1---2
Topology two_squares() {
  Topology t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  t.faces = {{1, 4},                                           // internal, owner 0 on the left
             {0, 1}, {4, 3}, {3, 0}, {1, 2}, {2, 5}, {5, 4}};  // boundary
  t.owner = {0, 0, 0, 0, 1, 1, 1};
  t.neighbour = {1};
  t.patches = {walls(1, 6)};
  return t;
}

// Unit tetrahedron, all faces outward, one patch.
Topology tet() {
  Topology t;
  t.dim = 3;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  t.owner = {0, 0, 0, 0};
  t.patches = {walls(0, 4)};
  return t;
}

void expect_error(const Topology& t, const std::vector<std::string>& parts) {
  try {
    t.build();
    ADD_FAILURE() << "expected an InputError containing '" << parts.front() << "'";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "message: " << msg << "\nmissing: " << p;
    }
  }
}

TEST(MeshChecks, GoodMeshesLoad) {
  EXPECT_NO_THROW(two_squares().build());
  EXPECT_NO_THROW(tet().build());
}

TEST(MeshChecks, OpenCell2D) {
  Topology t = two_squares();
  t.faces.erase(t.faces.begin() + 6);  // drop edge 5-4 of cell 1
  t.owner.erase(t.owner.begin() + 6);
  t.patches = {walls(1, 5)};
  expect_error(t, {"cell 1", "open"});
}

TEST(MeshChecks, OpenCell3D) {
  BoxSpec spec{Vec3(0, 0, 0), Vec3(1, 1, 1), 1, 1, 1};
  const Mesh hex = make_box_3d(spec);
  Topology t;
  t.dim = 3;
  t.points = hex.points();
  for (Index f = 0; f + 1 < hex.n_faces(); ++f) {  // all faces but the last
    auto fp = hex.face_points(f);
    t.faces.emplace_back(fp.begin(), fp.end());
    t.owner.push_back(0);
  }
  t.patches = {walls(0, static_cast<Index>(t.faces.size()))};
  expect_error(t, {"cell 0", "not closed", "open"});
}

TEST(MeshChecks, InconsistentlyOrientedFace) {
  Topology t = two_squares();
  t.faces[0] = {4, 1};  // the internal edge listed backwards
  expect_error(t, {"cell 0", "inconsistently oriented"});
  Topology u = tet();
  u.faces[2] = {1, 3, 2};
  expect_error(u, {"cell 0", "inconsistently oriented"});
}

TEST(MeshChecks, InvertedCell) {
  Topology t = tet();
  for (auto& f : t.faces) std::reverse(f.begin(), f.end());
  expect_error(t, {"cell 0", "inverted"});
  Topology u = two_squares();
  // Mirror both cells: every edge reversed, owner/neighbour kept.
  for (auto& f : u.faces) std::reverse(f.begin(), f.end());
  expect_error(u, {"cell 0", "inverted"});
}

TEST(MeshChecks, UnusedPoint) {
  Topology t = tet();
  t.points.emplace_back(5, 5, 5);
  expect_error(t, {"point 4", "unused"});
}

TEST(MeshChecks, FaceInNoPatch) {
  Topology t = two_squares();
  t.patches = {walls(1, 3), {"outlet", PatchKind::outlet, ParticleInteraction::escape, 5, 2}};
  expect_error(t, {"face 4", "no patch"});
  Topology u = tet();
  u.patches = {walls(0, 3)};
  expect_error(u, {"face 3", "no patch"});
}

TEST(MeshChecks, BadIndices) {
  Topology t = two_squares();
  t.faces[3] = {3, 9};
  expect_error(t, {"face 3", "point 9"});
  Topology u = two_squares();
  u.neighbour = {0};
  expect_error(u, {"face 0", "both owner and neighbour"});
  Topology v = two_squares();
  v.zones = {{"filter", "filter", {2}}};
  expect_error(v, {"zone 'filter'", "face 2", "not an internal face"});
  Topology w = tet();
  w.faces[1] = {0, 1, 1};
  expect_error(w, {"face 1", "twice"});
  Topology o = two_squares();
  o.owner.resize(1);  // owners of the internal faces only
  expect_error(o, {"owner list has 1 entries", "7 faces", "one entry per face"});
}

TEST(MeshChecks, AdjacencyAndTypes) {
  const Mesh m = two_squares().build();
  ASSERT_EQ(m.cell_cells(0).size(), 1u);
  EXPECT_EQ(m.cell_cells(0)[0], 1);
  EXPECT_EQ(m.cell_cells(1)[0], 0);
  EXPECT_EQ(m.cell_type(0), CellType::quad);
  // Counter-clockwise vertex loop of cell 1: a rotation of 1, 2, 5, 4.
  const auto cp = m.cell_points(1);
  ASSERT_EQ(cp.size(), 4u);
  const std::vector<Index> ccw = {1, 2, 5, 4};
  const auto start = std::find(ccw.begin(), ccw.end(), cp[0]) - ccw.begin();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(cp[k], ccw[(start + k) % 4]);
  // 3D box: interior hex has 6 neighbours; adjacency is symmetric.
  const Mesh box = make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 3, 3, 3});
  EXPECT_EQ(box.cell_cells(13).size(), 6u);
  for (Index c = 0; c < box.n_cells(); ++c) {
    for (Index n : box.cell_cells(c)) {
      const auto back = box.cell_cells(n);
      EXPECT_NE(std::find(back.begin(), back.end(), c), back.end());
    }
  }
}

TEST(MeshChecks, QualityOnShearedGrid) {
  // Parallelogram grid x += s y: the line of centres between left/right neighbours, d = (dx, 0),
  // meets the slanted face normal (1, -s) / sqrt(1 + s^2) at atan(s); up/down neighbours are
  // orthogonal. The line of centres passes through each face centroid: skewness 0.
  const Real s = 0.5;
  Mesh m = make_channel_2d({4.0, 1.0, 4, 4});
  std::vector<Vec3> pts = m.points();
  for (Vec3& p : pts) p.x() += s * p.y();
  m = testing::with_points(m, pts);
  Real max_no = 0;
  for (Index f = 0; f < m.n_internal_faces(); ++f)
    max_no = std::max(max_no, m.non_orthogonality(f));
  EXPECT_NEAR(max_no, std::atan(s), 1e-12);
  EXPECT_NEAR(m.total_volume(), 4.0, 1e-13);
  for (Index f = 0; f < m.n_internal_faces(); ++f) EXPECT_NEAR(m.skewness(f), 0.0, 1e-12);
  const std::string text = describe_mesh(m);
  EXPECT_NE(text.find("dimension: 2"), std::string::npos) << text;
  EXPECT_NE(text.find("quad 16"), std::string::npos) << text;
  EXPECT_NE(text.find("inlet: kind inlet"), std::string::npos) << text;
  EXPECT_NE(text.find("total area: 4"), std::string::npos) << text;
  // atan(0.5) = 26.565 degrees, printed with 3 significant digits.
  EXPECT_NE(quality_summary(m).find("non-orthogonality max 26.6 deg"), std::string::npos)
      << quality_summary(m);
}

TEST(MeshChecks, DescribeBoxWithFilter) {
  BoxSpec spec{Vec3(0, 0, 0), Vec3(2, 1, 1), 4, 2, 3, true};
  spec.filter_x = 1.0;
  const Mesh m = make_box_3d(spec);
  const std::string text = describe_mesh(m);
  // 4 x 2 x 3 boxes of 6 tets; the filter plane x = 1 holds 2 x 3 squares of 2 triangles.
  EXPECT_NE(text.find("dimension: 3"), std::string::npos) << text;
  EXPECT_NE(text.find("cells: 144 (tetra 144)"), std::string::npos) << text;
  EXPECT_NE(text.find("filter: role filter, 12 faces, area 1"), std::string::npos) << text;
  EXPECT_NE(text.find("walls: kind wall, particles block"), std::string::npos) << text;
  EXPECT_NE(text.find("total volume: 2"), std::string::npos) << text;
}

TEST(MeshChecks, SkewnessOfKnownPair) {
  // Cell 0 = unit square, cell 1 = [1,2]x[0,1] with its top-right corner raised: the line of
  // centres no longer crosses the shared face at its midpoint.
  Topology t = two_squares();
  t.points[5] = {2, 3, 0};  // cell 1 becomes the trapezoid (1,0),(2,0),(2,3),(1,1)
  const Mesh m = t.build();
  // Cell 1: trapezoid with parallel vertical sides of length 1 (x=1) and 3 (x=2), width 1:
  // area 2, centroid x = 1 + (1 + 2*3) / (3 (1 + 3)) = 1 + 7/12, y by triangles.
  const Vec3 c0(0.5, 0.5, 0);
  // y_c of the trapezoid: split into triangles (1,0),(2,0),(2,3) [area 1.5, y 1] and
  // (1,0),(2,3),(1,1) [area 0.5, y 4/3].
  const Vec3 c1(1 + 7.0 / 12, (1.5 * 1 + 0.5 * 4.0 / 3) / 2, 0);
  EXPECT_NEAR((m.cell_centroid(1) - c1).norm(), 0, 1e-14);
  // Line of centres crosses x = 1 at y_i; face centroid at y = 0.5.
  const Real yi = c0.y() + (c1.y() - c0.y()) * (1 - c0.x()) / (c1.x() - c0.x());
  EXPECT_NEAR(m.skewness(0), std::abs(yi - 0.5) / (c1 - c0).norm(), 1e-14);
  EXPECT_NEAR(m.non_orthogonality(0), std::atan2(c1.y() - c0.y(), c1.x() - c0.x()), 1e-14);
}

}  // namespace
}  // namespace frazil::mesh
