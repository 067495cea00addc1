// Volume and centroid of single known cells (2D polygons, 3D polyhedra), each mapped by an
// affine map x -> A x + b: the exact volume is det(A) V_0 and the centroid A c_0 + b, where
// V_0 and c_0 are the textbook values of the reference shape. Also checks the cell type
// classification and that the cell is closed.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mesh/cell_builder.hpp"
#include "mesh/mesh.hpp"

namespace frazil::mesh {
namespace {

Mat3 affine_matrix(int dim) {
  Mat3 a;
  if (dim == 2) {
    a << 1.1, 0.3, 0.0, -0.2, 0.9, 0.0, 0.0, 0.0, 1.0;
  } else {
    a << 1.0, 0.3, 0.1, 0.2, 1.5, 0.0, 0.0, 0.4, 0.8;
  }
  return a;
}
const Vec3 kShift(10.0, -3.0, 0.0);

std::vector<Vec3> mapped(int dim, std::vector<Vec3> pts) {
  const Mat3 a = affine_matrix(dim);
  for (Vec3& p : pts) p = a * p + (dim == 2 ? kShift : Vec3(kShift + Vec3(0, 0, 7)));
  return pts;
}

struct Shape {
  const char* name;
  int dim;
  CellType type;
  std::vector<Vec3> points;  // reference coordinates, VTK order (2D: counter-clockwise)
  Real volume;               // exact, reference coordinates
  Vec3 centroid;
};

// Single-cell mesh with all faces in one wall patch, built from the cell's points.
Mesh single_cell(const Shape& s) {
  CellList cells;
  std::vector<Index> ids(s.points.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<Index>(i);
  cells.add(s.type, ids);
  std::vector<Patch> patches = {{"walls", PatchKind::wall, ParticleInteraction::block, 0, 0}};
  return build_mesh_from_cells(s.dim, mapped(s.dim, s.points), cells, patches,
                               [](std::span<const Index>) { return 0; });
}

class KnownShape : public ::testing::TestWithParam<Shape> {};

TEST_P(KnownShape, VolumeCentroidAndType) {
  const Shape& s = GetParam();
  const Mesh m = single_cell(s);
  ASSERT_EQ(m.n_cells(), 1);
  const Mat3 a = affine_matrix(s.dim);
  const Real det = a.determinant();
  const Vec3 shift = s.dim == 2 ? kShift : Vec3(kShift + Vec3(0, 0, 7));
  const Vec3 c = a * s.centroid + shift;
  EXPECT_NEAR(m.cell_volume(0), det * s.volume, 1e-13 * s.volume) << s.name;
  EXPECT_NEAR((m.cell_centroid(0) - c).norm(), 0.0, 1e-13 * c.norm()) << s.name;
  EXPECT_EQ(m.cell_type(0), s.type) << s.name;
  EXPECT_EQ(m.cell_points(0).size(), s.points.size());
  // The cell point list is the input order (VTK order / counter-clockwise), up to a rotation
  // in 2D: compare as sets and, for 3D standard shapes, exactly.
  if (s.dim == 3) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      EXPECT_EQ(m.cell_points(0)[i], static_cast<Index>(i)) << s.name << " point " << i;
    }
  }
}

const Real kS3 = std::sqrt(3.0);

INSTANTIATE_TEST_SUITE_P(
    Mesh, KnownShape,
    ::testing::Values(
        // Triangle: area = |cross| / 2, centroid = vertex mean.
        Shape{"triangle",
              2,
              CellType::triangle,
              {{1, 1, 0}, {4, 2, 0}, {2, 5, 0}},
              5.5,
              Vec3(7.0 / 3, 8.0 / 3, 0)},
        // Skewed quad = triangles (0,1,2) of area 6, centroid (3,1) and (0,2,3) of area 3.5,
        // centroid (2,5/3).
        Shape{"skewed quad",
              2,
              CellType::quad,
              {{0, 0, 0}, {4, 0, 0}, {5, 3, 0}, {1, 2, 0}},
              9.5,
              Vec3((6 * 3 + 3.5 * 2) / 9.5, (6 * 1 + 3.5 * 5.0 / 3) / 9.5, 0)},
        // Non-convex "arrow": 4x4 square minus the triangle (0,4),(2,1),(4,4) of area 6,
        // centroid (2,3): area 10, centroid (16 (2,2) - 6 (2,3)) / 10.
        Shape{"non-convex pentagon",
              2,
              CellType::polygon,
              {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {2, 1, 0}, {0, 4, 0}},
              10.0,
              Vec3(2.0, 1.4, 0)},
        // Tetrahedron on the axes: V = abc / 6, centroid = vertex mean.
        Shape{"tetra",
              3,
              CellType::tetra,
              {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0, 4}},
              4.0,
              Vec3(0.5, 0.75, 1.0)},
        // Unit cube (mapped to a parallelepiped).
        Shape{"hexahedron",
              3,
              CellType::hexahedron,
              {{0, 0, 0},
               {1, 0, 0},
               {1, 1, 0},
               {0, 1, 0},
               {0, 0, 1},
               {1, 0, 1},
               {1, 1, 1},
               {0, 1, 1}},
              1.0,
              Vec3(0.5, 0.5, 0.5)},
        // Square frustum, bottom [0,2]^2 (A1 = 4), top [0.5,1.5]^2 at h = 1 (A2 = 1):
        // V = h/3 (A1 + A2 + sqrt(A1 A2)) = 7/3,
        // z_c = h (A1 + 2 sqrt(A1 A2) + 3 A2) / (4 (A1 + sqrt(A1 A2) + A2)) = 11/28.
        Shape{"frustum hexahedron",
              3,
              CellType::hexahedron,
              {{0, 0, 0},
               {2, 0, 0},
               {2, 2, 0},
               {0, 2, 0},
               {0.5, 0.5, 1},
               {1.5, 0.5, 1},
               {1.5, 1.5, 1},
               {0.5, 1.5, 1}},
              7.0 / 3,
              Vec3(1, 1, 11.0 / 28)},
        // Right prism: triangle (0,0),(1,0),(0,1) (VTK base normal outwards: clockwise from
        // above) extruded to z = 2: V = 1/2 * 2, centroid (1/3, 1/3, 1).
        Shape{"wedge",
              3,
              CellType::wedge,
              {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 2}, {0, 1, 2}, {1, 0, 2}},
              1.0,
              Vec3(1.0 / 3, 1.0 / 3, 1.0)},
        // Pyramid, base [0,2]^2, apex (0.5, 0.7, 3): V = A h / 3 = 4,
        // centroid = base centroid + (apex - base centroid) / 4.
        Shape{"pyramid",
              3,
              CellType::pyramid,
              {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0.5, 0.7, 3}},
              4.0,
              Vec3(1 - 0.5 / 4, 1 - 0.3 / 4, 0.75)}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (char& ch : n) {
        if (ch == ' ' || ch == '-') ch = '_';
      }
      return n;
    });

// A regular hexagonal prism (side 1, height 2) given as raw faces: a general polyhedron with
// two hexagonal faces. V = (3 sqrt(3) / 2) * 2, centroid at the axis midpoint.
TEST(KnownShapePolyhedron, HexagonalPrism) {
  std::vector<Vec3> pts;
  for (int layer = 0; layer < 2; ++layer) {
    for (int k = 0; k < 6; ++k) {
      const Real t = k * std::numbers::pi / 3;
      pts.emplace_back(std::cos(t), std::sin(t), 2.0 * layer);
    }
  }
  pts = mapped(3, pts);
  std::vector<std::vector<Index>> faces;
  faces.push_back({5, 4, 3, 2, 1, 0});    // bottom, normal -z
  faces.push_back({6, 7, 8, 9, 10, 11});  // top, normal +z
  for (Index k = 0; k < 6; ++k) {
    const Index k1 = (k + 1) % 6;
    faces.push_back({k, k1, Index(k1 + 6), Index(k + 6)});
  }
  const Index nf = static_cast<Index>(faces.size());
  const Mesh m =
      Mesh::from_topology(3, pts, faces, std::vector<Index>(nf, 0), {},
                          {{"walls", PatchKind::wall, ParticleInteraction::block, 0, nf}}, {});
  const Real det = affine_matrix(3).determinant();
  EXPECT_NEAR(m.cell_volume(0), det * 3 * kS3, 1e-13);
  const Vec3 c = affine_matrix(3) * Vec3(0, 0, 1) + Vec3(kShift + Vec3(0, 0, 7));
  EXPECT_NEAR((m.cell_centroid(0) - c).norm(), 0.0, 1e-13);
  EXPECT_EQ(m.cell_type(0), CellType::polyhedron);
  EXPECT_EQ(m.cell_points(0).size(), 12u);
}

// Non-planar faces: a hexahedron with one corner lifted has warped faces; the fan convention
// keeps every cell exactly closed and the two cells sharing a warped face split the volume of
// the union without gap: sum of volumes = volume of the union computed as a single cell.
TEST(KnownShapePolyhedron, WarpedFacesStayClosedAndAdditive) {
  BoxSpec spec{Vec3(0, 0, 0), Vec3(2, 1, 1), 2, 1, 1};
  Mesh two = make_box_3d(spec);
  std::vector<Vec3> pts = two.points();
  pts[4].z() += 0.3;   // point (1, 0, 0), shared by both hexes: warps their common face
  pts[10].x() += 0.2;  // point (1, 1, 1)
  std::vector<std::vector<Index>> faces;
  std::vector<Index> owner, neighbour;
  for (Index f = 0; f < two.n_faces(); ++f) {
    auto fp = two.face_points(f);
    faces.emplace_back(fp.begin(), fp.end());
    owner.push_back(two.owner(f));
    if (f < two.n_internal_faces()) neighbour.push_back(two.neighbour(f));
  }
  const Mesh warped =
      Mesh::from_topology(3, pts, faces, owner, neighbour, two.patches(), two.face_zones());
  for (Index c = 0; c < 2; ++c) {
    Vec3 s = Vec3::Zero();
    for (Index f : warped.cell_faces(c)) {
      s += warped.owner(f) == c ? warped.face_area_vector(f) : Vec3(-warped.face_area_vector(f));
    }
    EXPECT_LT(s.norm(), 1e-15);
  }
  // The union: the same boundary faces around one cell (the internal face dropped).
  std::vector<std::vector<Index>> bfaces(faces.begin() + warped.n_internal_faces(), faces.end());
  std::vector<Patch> one = {
      {"walls", PatchKind::wall, ParticleInteraction::block, 0, static_cast<Index>(bfaces.size())}};
  const Mesh uni =
      Mesh::from_topology(3, pts, bfaces, std::vector<Index>(bfaces.size(), 0), {}, one, {});
  EXPECT_NEAR(warped.total_volume(), uni.total_volume(), 1e-15);
  const Vec3 moment = warped.cell_volume(0) * warped.cell_centroid(0) +
                      warped.cell_volume(1) * warped.cell_centroid(1);
  EXPECT_NEAR((moment / warped.total_volume() - uni.cell_centroid(0)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace frazil::mesh
