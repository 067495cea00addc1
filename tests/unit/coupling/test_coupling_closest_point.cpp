// Closest points on segments, triangles (Ericson §5.1.5: each vertex, edge and the interior
// region) and polygon fans against hand-computed points; the face-box grid lists every box
// that overlaps a query (against a brute-force test of all boxes).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "coupling/closest_point.hpp"
#include "coupling/face_box_grid.hpp"

namespace frazil::coupling {
namespace {

void expect_point(const Vec3& got, const Vec3& want) {
  EXPECT_NEAR((got - want).norm(), 0, 1e-15) << got.transpose() << " vs " << want.transpose();
}

TEST(ClosestPoint, Segment) {
  const Vec3 a(0, 0, 0), b(2, 0, 0);
  expect_point(closest_point_on_segment(Vec3(0.5, 1, 0), a, b), Vec3(0.5, 0, 0));
  expect_point(closest_point_on_segment(Vec3(-1, 1, 0), a, b), a);
  expect_point(closest_point_on_segment(Vec3(3, -1, 0), a, b), b);
  // Diagonal segment: (1, 0) projects onto its midpoint.
  expect_point(closest_point_on_segment(Vec3(1, 0, 0), a, Vec3(1, 1, 0)), Vec3(0.5, 0.5, 0));
  // A 2-point face is its segment.
  const Vec3 edge[2] = {a, b};
  expect_point(closest_point_on_face(Vec3(1.5, -2, 0), edge), Vec3(1.5, 0, 0));
}

// Right triangle a = 0, b = 2 e_x, c = 2 e_y: one query per Voronoi region.
TEST(ClosestPoint, TriangleRegions) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  auto q = [&](const Vec3& x) { return closest_point_on_triangle(x, a, b, c); };
  expect_point(q(Vec3(0.5, 0.5, 3)), Vec3(0.5, 0.5, 0));  // interior: straight below
  expect_point(q(Vec3(1, -1, 1)), Vec3(1, 0, 0));         // edge ab
  expect_point(q(Vec3(-1, 1, 0.5)), Vec3(0, 1, 0));       // edge ac
  expect_point(q(Vec3(2, 2, -1)), Vec3(1, 1, 0));         // edge bc: (2,2) onto x + y = 2
  expect_point(q(Vec3(-1, -1, 0)), a);                    // vertex a
  expect_point(q(Vec3(3, -0.5, 0)), b);                   // vertex b: beyond ab and before bc
  expect_point(q(Vec3(-0.5, 3, 1)), c);                   // vertex c
  // The same triangle with its points in the other order.
  expect_point(closest_point_on_triangle(Vec3(2, 2, -1), a, c, b), Vec3(1, 1, 0));
}

// Tilted triangle e_x, e_y, e_z (plane x + y + z = 1, normal (1,1,1)/sqrt 3).
TEST(ClosestPoint, TiltedTriangle) {
  const Vec3 a(1, 0, 0), b(0, 1, 0), c(0, 0, 1);
  // (1,1,1) - t (1,1,1) on the plane at t = 2/3: the centroid.
  expect_point(closest_point_on_triangle(Vec3(1, 1, 1), a, b, c), Vec3(1, 1, 1) / 3.0);
  // (2,2,-1) projects onto the plane outside the triangle, beyond edge ab, at whose
  // midpoint x - p = (1.5, 1.5, -1) is normal to ab = (-1, 1, 0).
  expect_point(closest_point_on_triangle(Vec3(2, 2, -1), a, b, c), Vec3(0.5, 0.5, 0));
  // Along the outward normal through vertex c.
  expect_point(closest_point_on_triangle(Vec3(-1, -1, 3), a, b, c), c);
}

TEST(ClosestPoint, DegenerateTriangleOnALine) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  expect_point(closest_point_on_triangle(Vec3(1.5, 1, 0), a, b, c), Vec3(1.5, 0, 0));
  expect_point(closest_point_on_triangle(Vec3(1.5, 1, 0), a, c, b), Vec3(1.5, 0, 0));
}

// Unit square in z = 0 (4-point face: the fan about (0.5, 0.5, 0)), and a regular pentagon.
TEST(ClosestPoint, PolygonFan) {
  const std::vector<Vec3> square = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  expect_point(closest_point_on_face(Vec3(0.3, 0.8, 2), square), Vec3(0.3, 0.8, 0));
  expect_point(closest_point_on_face(Vec3(0.5, 0.5, -1), square), Vec3(0.5, 0.5, 0));
  expect_point(closest_point_on_face(Vec3(1.5, 0.5, 1), square), Vec3(1, 0.5, 0));   // edge
  expect_point(closest_point_on_face(Vec3(0.2, -0.7, 1), square), Vec3(0.2, 0, 0));  // edge
  expect_point(closest_point_on_face(Vec3(2, 2, 1), square), Vec3(1, 1, 0));         // vertex
  expect_point(closest_point_on_face(Vec3(-1, 3, 0), square), Vec3(0, 1, 0));        // vertex
  // Regular pentagon of circumradius 1 in the plane x = 2: a point beyond a vertex's
  // direction at radius 3 goes to that vertex; beyond an edge's midpoint to the midpoint.
  std::vector<Vec3> pentagon;
  const Real step = 2 * 3.14159265358979323846 / 5;
  for (int k = 0; k < 5; ++k) pentagon.emplace_back(2, std::cos(k * step), std::sin(k * step));
  expect_point(closest_point_on_face(Vec3(2.5, 3, 0), pentagon), pentagon[0]);
  const Vec3 mid = 0.5 * (pentagon[1] + pentagon[2]);
  const Vec3 out = Vec3(2, 0, 0) + 2 * (mid - Vec3(2, 0, 0));
  EXPECT_NEAR((closest_point_on_face(out + Vec3(-0.3, 0, 0), pentagon) - mid).norm(), 0, 1e-14);
  // Inside: straight across the plane.
  expect_point(closest_point_on_face(Vec3(5, 0.1, -0.2), pentagon), Vec3(2, 0.1, -0.2));
}

TEST(FaceBoxGrid, ListsEveryOverlappingBox) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<Real> u(0, 1), size(0, 0.05);
  for (const bool flat : {false, true}) {  // flat: all boxes in z = 0 (2D faces)
    std::vector<Box3> boxes;
    for (int k = 0; k < 500; ++k) {
      const Vec3 lo(u(rng), u(rng), flat ? 0 : u(rng));
      const Vec3 ext(size(rng), size(rng), flat ? 0 : size(rng));
      boxes.emplace_back(lo, lo + ext);
    }
    boxes.emplace_back(Vec3(0.2, 0.2, 0), Vec3(0.9, 0.25, 0));  // one long face
    const FaceBoxGrid grid(boxes);
    std::vector<Index> got;
    for (int t = 0; t < 300; ++t) {
      const Vec3 c(1.2 * u(rng) - 0.1, 1.2 * u(rng) - 0.1, flat ? 0 : 1.2 * u(rng) - 0.1);
      const Vec3 h = Vec3::Constant(0.08 * u(rng));
      const Box3 q(c - h, c + h);
      grid.query(q, got);
      ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
      ASSERT_EQ(std::adjacent_find(got.begin(), got.end()), got.end());
      for (Index k = 0; k < static_cast<Index>(boxes.size()); ++k) {
        if (boxes[k].intersects(q)) {
          ASSERT_TRUE(std::binary_search(got.begin(), got.end(), k)) << "box " << k;
        }
      }
    }
  }
  std::vector<Index> none = {3};
  FaceBoxGrid().query(Box3(Vec3::Zero(), Vec3::Ones()), none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace frazil::coupling
