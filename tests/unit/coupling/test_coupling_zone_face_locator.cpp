// The nearest face of a face zone (coupling/zone_face_locator.hpp; its distances are those of
// closest_point.hpp, tested in test_coupling_closest_point.cpp): on a flat zone the nearest face
// is the one holding the point's foot on the zone plane, found here independently (the y-range of
// an edge in 2D, barycentric coordinates in the triangles of a tetrahedral box in 3D) for points on
// both sides and far from the plane.
#include "coupling/zone_face_locator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"

namespace frazil::coupling {
namespace {

TEST(ZoneFaceLocator, TheEdgeHoldingTheFootInAGradedChannel) {
  const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 20, 10, 3.0, false, 0.01});
  const mesh::FaceZone& z = *m.find_zone("filter");
  const ZoneFaceLocator loc(m, z.faces);
  std::mt19937 gen(7);
  std::uniform_real_distribution<Real> ux(0.0, 0.02), uy(0.0, 0.01);
  for (int t = 0; t < 200; ++t) {
    const Vec3 x(ux(gen), uy(gen), 0);
    const Index k = loc.nearest(x);
    ASSERT_GE(k, 0);
    const auto pts = m.face_points(z.faces[k]);
    const Real y0 = m.points()[pts[0]].y(), y1 = m.points()[pts[1]].y();
    EXPECT_LE(std::min(y0, y1), x.y());
    EXPECT_GE(std::max(y0, y1), x.y());
  }
}

TEST(ZoneFaceLocator, TheTriangleHoldingTheFootInATetrahedralBox) {
  const Real xf = 0.5;
  const mesh::Mesh m = mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 4, 4, 4, true, xf});
  const mesh::FaceZone& z = *m.find_zone("filter");
  ASSERT_EQ(z.faces.size(), 32u);  // 16 squares, two triangles each
  const ZoneFaceLocator loc(m, z.faces);
  std::mt19937 gen(11);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  for (int t = 0; t < 300; ++t) {
    const Vec3 x(u(gen), u(gen), u(gen));
    const Index k = loc.nearest(x);
    ASSERT_GE(k, 0);
    // Barycentric coordinates of the foot (y, z) in the triangle (y, z) of the face.
    const auto pts = m.face_points(z.faces[k]);
    ASSERT_EQ(pts.size(), 3u);
    const auto& P = m.points();
    const Eigen::Vector2d p(x.y(), x.z()), a(P[pts[0]].y(), P[pts[0]].z()),
        b(P[pts[1]].y(), P[pts[1]].z()), c(P[pts[2]].y(), P[pts[2]].z());
    Eigen::Matrix2d T;
    T.col(0) = b - a;
    T.col(1) = c - a;
    const Eigen::Vector2d l = T.inverse() * (p - a);
    const Real tol = 1e-12;
    EXPECT_GE(l(0), -tol) << "point " << x.transpose();
    EXPECT_GE(l(1), -tol) << "point " << x.transpose();
    EXPECT_LE(l(0) + l(1), 1 + tol) << "point " << x.transpose();
  }
}

TEST(ZoneFaceLocator, AnEmptyZoneIsRefused) {
  const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 4, 2});
  EXPECT_THROW(ZoneFaceLocator(m, std::vector<Index>{}), InputError);
}

}  // namespace
}  // namespace frazil::coupling
