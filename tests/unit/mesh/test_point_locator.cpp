// Point location: on structured grids the containing cell is known analytically; on jittered
// (random) meshes every random point is contained by exactly one cell (brute force over all
// cells with the exact test), the walk from any hint and the kd-tree path find that cell, and
// points outside the domain are reported as such (with the boundary face the walk left by).

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"
#include "mesh_test_helpers.hpp"

namespace frazil::mesh {
namespace {

TEST(PointLocator, StructuredGridAnalyticCell) {
  const Mesh m = make_channel_2d({2.0, 1.0, 10, 5});
  const PointLocator loc(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> ux(0, 2), uy(0, 1);
  for (int k = 0; k < 500; ++k) {
    const Vec3 x(ux(rng), uy(rng), 0);
    const Index c = loc.locate(x);
    ASSERT_NE(c, kInvalidIndex);
    // Quads are numbered i + nx j (row by row) by the generator.
    const Index i = static_cast<Index>(std::floor(x.x() / 0.2));
    const Index j = static_cast<Index>(std::floor(x.y() / 0.2));
    EXPECT_EQ(c, i + 10 * j) << x.transpose();
  }
  const Mesh b = make_box_3d({Vec3(0, 0, 0), Vec3(1, 2, 3), 4, 4, 6});
  const PointLocator lb(b);
  std::uniform_real_distribution<Real> u(0, 1);
  for (int k = 0; k < 500; ++k) {
    const Vec3 x(u(rng), 2 * u(rng), 3 * u(rng));
    const Index i = static_cast<Index>(std::floor(x.x() / 0.25));
    const Index j = static_cast<Index>(std::floor(x.y() / 0.5));
    const Index kk = static_cast<Index>(std::floor(x.z() / 0.5));
    EXPECT_EQ(lb.locate(x), i + 4 * (j + 4 * kk)) << x.transpose();
  }
}

TEST(PointLocator, PointsExactlyOnFacesAndVertices) {
  for (bool tri : {false, true}) {
    const Mesh m = make_channel_2d({1.0, 1.0, 4, 4, 1.0, tri});
    const PointLocator loc(m);
    for (Index p = 0; p < m.n_points(); ++p) {  // every vertex, including boundary corners
      const Index c = loc.locate(m.points()[p]);
      ASSERT_NE(c, kInvalidIndex) << "vertex " << p;
      EXPECT_TRUE(loc.contains(c, m.points()[p]));
    }
    for (Index f = 0; f < m.n_faces(); ++f) {  // every edge midpoint, boundary ones too
      const Index c = loc.locate_from(m.face_centroid(f), 0);
      ASSERT_NE(c, kInvalidIndex) << "face " << f;
      EXPECT_TRUE(c == m.owner(f) || c == m.neighbour(f)) << "face " << f << " cell " << c;
    }
  }
  const Mesh t = make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 3, 3, 3, true});
  const PointLocator lt(t);
  for (Index f = 0; f < t.n_faces(); ++f) {
    const Index c = lt.locate_from(t.face_centroid(f), 5);
    EXPECT_TRUE(c == t.owner(f) || c == t.neighbour(f)) << "face " << f << " cell " << c;
  }
  for (Index p = 0; p < t.n_points(); ++p) EXPECT_NE(lt.locate(t.points()[p]), kInvalidIndex);
}

struct RandomCase {
  const char* name;
  Mesh mesh;
  Vec3 lo, hi;
};

RandomCase random_case(int which) {
  switch (which) {
    case 0:
      return {"jittered quads", testing::jittered(make_channel_2d({3.0, 1.0, 12, 6}), 0.05, 11),
              Vec3(0, 0, 0), Vec3(3, 1, 0)};
    case 1:
      return {"jittered triangles",
              testing::jittered(make_channel_2d({3.0, 1.0, 12, 6, 1.0, true}), 0.05, 12),
              Vec3(0, 0, 0), Vec3(3, 1, 0)};
    case 2:  // jittered hexes have warped faces: exercises the winding-number test
      return {"jittered hexes",
              testing::jittered(make_box_3d({Vec3(0, 0, 0), Vec3(2, 1, 1), 6, 4, 4}), 0.04, 13),
              Vec3(0, 0, 0), Vec3(2, 1, 1)};
    default:
      return {
          "jittered tets",
          testing::jittered(make_box_3d({Vec3(0, 0, 0), Vec3(2, 1, 1), 5, 3, 3, true}), 0.04, 14),
          Vec3(0, 0, 0), Vec3(2, 1, 1)};
  }
}

class RandomMeshLocation : public ::testing::TestWithParam<int> {};

TEST_P(RandomMeshLocation, WalkTreeAndBruteForceAgree) {
  const RandomCase rc = random_case(GetParam());
  const Mesh& m = rc.mesh;
  const PointLocator loc(m);
  const int dim = m.dim();
  std::mt19937 rng(100 + GetParam());
  std::uniform_real_distribution<Real> u(0, 1);
  std::uniform_int_distribution<Index> any_cell(0, m.n_cells() - 1);
  for (int k = 0; k < 300; ++k) {
    Vec3 x = Vec3::Zero();
    for (int d = 0; d < dim; ++d) x[d] = rc.lo[d] + (rc.hi[d] - rc.lo[d]) * u(rng);
    Index brute = kInvalidIndex;
    int n_containing = 0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      if (loc.contains(c, x)) {
        ++n_containing;
        brute = c;
      }
    }
    ASSERT_EQ(n_containing, 1) << rc.name << ": point " << x.transpose();
    EXPECT_EQ(loc.locate(x), brute) << rc.name;
    EXPECT_EQ(loc.locate_by_tree(x), brute) << rc.name;
    EXPECT_EQ(loc.locate_from(x, any_cell(rng)), brute) << rc.name;
    // A small move from the containing cell (the particle case).
    Vec3 y = x;
    for (int d = 0; d < dim; ++d) y[d] += 0.02 * (u(rng) - 0.5);
    bool inside = true;
    for (int d = 0; d < dim; ++d) inside = inside && y[d] > rc.lo[d] && y[d] < rc.hi[d];
    if (inside) {
      EXPECT_EQ(loc.locate_from(y, brute), loc.locate_by_tree(y)) << rc.name;
    }
  }
}

TEST_P(RandomMeshLocation, OutsidePointsDetected) {
  const RandomCase rc = random_case(GetParam());
  const Mesh& m = rc.mesh;
  const PointLocator loc(m);
  const int dim = m.dim();
  std::mt19937 rng(200 + GetParam());
  std::uniform_real_distribution<Real> u(0, 1);
  const Index outlet = static_cast<Index>(m.find_patch("outlet") - m.patches().data());
  for (int k = 0; k < 200; ++k) {
    Vec3 x = Vec3::Zero();
    for (int d = 0; d < dim; ++d) x[d] = rc.lo[d] + (rc.hi[d] - rc.lo[d]) * u(rng);
    const Index inside = loc.locate(x);
    ASSERT_NE(inside, kInvalidIndex);
    // Push the point past the outlet (x = hi.x) by a little: outside, and the walk from the
    // inside cell leaves through an outlet face.
    Vec3 y = x;
    y.x() = rc.hi.x() + 1e-3 + 0.1 * u(rng);
    Index exit = kInvalidIndex;
    EXPECT_EQ(loc.locate_from(y, inside, &exit), kInvalidIndex) << rc.name;
    EXPECT_EQ(loc.locate(y), kInvalidIndex) << rc.name;
    ASSERT_NE(exit, kInvalidIndex) << rc.name;
    EXPECT_TRUE(m.is_boundary_face(exit));
    // Points far away in any direction.
    Vec3 z = x;
    z[k % dim] += (k % 2 ? 1 : -1) * 10.0;
    EXPECT_EQ(loc.locate(z), kInvalidIndex) << rc.name;
    if (std::abs(y.y() - x.y()) < 1e-12 && exit != kInvalidIndex) {
      EXPECT_EQ(m.patch_of_face(exit), outlet) << rc.name;
    }
  }
}

// A non-convex cell (the "arrow" pentagon (0,0),(4,0),(4,4),(2,1),(0,4), notch at the top):
// the winding-number test must place points in the notch outside, points under it inside.
TEST(PointLocator, NonConvexPolygonCell) {
  const std::vector<Vec3> pts = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {2, 1, 0}, {0, 4, 0}};
  std::vector<std::vector<Index>> faces = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}};
  const Mesh m =
      Mesh::from_topology(2, pts, faces, std::vector<Index>(5, 0), {},
                          {{"walls", PatchKind::wall, ParticleInteraction::block, 0, 5}}, {});
  const PointLocator loc(m);
  EXPECT_EQ(loc.locate(Vec3(2, 0.5, 0)), 0);    // under the notch tip
  EXPECT_EQ(loc.locate(Vec3(0.3, 3.3, 0)), 0);  // in the left prong (its edge is at y = 3.55)
  EXPECT_EQ(loc.locate(Vec3(3.7, 3.3, 0)), 0);  // in the right prong
  EXPECT_EQ(loc.locate(Vec3(2, 1, 0)), 0);      // on the notch vertex
  EXPECT_EQ(loc.locate(Vec3(2, 2, 0)), kInvalidIndex);  // in the notch: outside the domain
  EXPECT_EQ(loc.locate(Vec3(2, 3.9, 0)), kInvalidIndex);
  EXPECT_EQ(loc.locate(Vec3(0.5, 3.5, 0)), kInvalidIndex);  // just above the left edge
  EXPECT_EQ(loc.locate(Vec3(5, 1, 0)), kInvalidIndex);
}

INSTANTIATE_TEST_SUITE_P(Mesh, RandomMeshLocation, ::testing::Values(0, 1, 2, 3));

}  // namespace
}  // namespace frazil::mesh
