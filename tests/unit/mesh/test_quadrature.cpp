// Face quadrature (method.md §1.8): the rule of degree p integrates every polynomial of degree
// <= p exactly over every face. Reference integrals come from independent rules: Simpson's rule
// on edges (exact to degree 3) and, on planar 3D faces, a vertex-0 triangulation (a different
// split from the fan of the code) with the Strang-Fix 4-point degree-3 triangle rule.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mesh/cell_builder.hpp"
#include "mesh/mesh.hpp"
#include "mesh_test_helpers.hpp"

namespace frazil::mesh {
namespace {

// Random polynomial of total degree <= p in x, y, z (coefficients fixed by the seed).
struct Poly {
  int degree;
  std::vector<std::array<int, 3>> powers;
  std::vector<Real> coef;
  Poly(int p, unsigned seed) : degree(p) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    for (int a = 0; a <= p; ++a) {
      for (int b = 0; a + b <= p; ++b) {
        for (int c = 0; a + b + c <= p; ++c) {
          powers.push_back({a, b, c});
          coef.push_back(u(rng));
        }
      }
    }
  }
  Real operator()(const Vec3& x) const {
    Real s = 0;
    for (std::size_t k = 0; k < coef.size(); ++k) {
      s += coef[k] * std::pow(x.x(), powers[k][0]) * std::pow(x.y(), powers[k][1]) *
           std::pow(x.z(), powers[k][2]);
    }
    return s;
  }
};

// Strang-Fix degree-3 rule on a triangle (weights -27/48, 25/48 x 3): reference only.
Real triangle_integral(const Vec3& a, const Vec3& b, const Vec3& c, const Poly& f) {
  const Real area = 0.5 * (b - a).cross(c - a).norm();
  const Vec3 g = (a + b + c) / 3.0;
  const Real s =
      -27.0 / 48 * f(g) + 25.0 / 48 *
                              (f(0.6 * a + 0.2 * b + 0.2 * c) + f(0.2 * a + 0.6 * b + 0.2 * c) +
                               f(0.2 * a + 0.2 * b + 0.6 * c));
  return area * s;
}

Real reference_integral(const Mesh& m, Index f, const Poly& p) {
  const auto fp = m.face_points(f);
  const auto& x = m.points();
  if (m.dim() == 2) {
    const Vec3& a = x[fp[0]];
    const Vec3& b = x[fp[1]];
    return (b - a).norm() / 6.0 * (p(a) + 4.0 * p(0.5 * (a + b)) + p(b));
  }
  Real s = 0;
  for (std::size_t i = 1; i + 1 < fp.size(); ++i) {
    s += triangle_integral(x[fp[0]], x[fp[i]], x[fp[i + 1]], p);
  }
  return s;
}

void expect_exact(const Mesh& m, const char* what) {
  for (int degree = 1; degree <= 3; ++degree) {
    const FaceQuadrature q = face_quadrature(m, degree);
    ASSERT_EQ(q.offset.size(), static_cast<std::size_t>(m.n_faces()) + 1);
    for (int pd = 0; pd <= degree; ++pd) {
      const Poly poly(pd, 17u + static_cast<unsigned>(pd));
      for (Index f = 0; f < m.n_faces(); ++f) {
        Real sum_w = 0;
        Real integral = 0;
        for (Index g = q.offset[f]; g < q.offset[f + 1]; ++g) {
          sum_w += q.weights[g];
          integral += q.weights[g] * poly(q.points[g]);
        }
        integral *= m.face_area(f);
        const Real ref = reference_integral(m, f, poly);
        EXPECT_NEAR(sum_w, 1.0, 1e-14);
        ASSERT_NEAR(integral, ref, 1e-12 * (1 + std::abs(ref)))
            << what << ": face " << f << ", rule degree " << degree << ", poly degree " << pd;
      }
    }
  }
}

TEST(FaceQuadrature, ChannelEdgesJittered) {
  ChannelSpec spec{1.0, 1.0, 5, 4};
  expect_exact(testing::jittered(make_channel_2d(spec), 0.04, 1), "quads");
  spec.triangles = true;
  expect_exact(testing::jittered(make_channel_2d(spec), 0.04, 2), "triangles");
}

TEST(FaceQuadrature, TetFacesJittered) {
  BoxSpec spec{Vec3(0, 0, 0), Vec3(1, 1, 1), 3, 3, 3, true};
  expect_exact(testing::jittered(make_box_3d(spec), 0.05, 3), "tets");
}

TEST(FaceQuadrature, PlanarQuadAndPolygonFaces) {
  // Frustum hexahedron (trapezoidal, non-parallelogram side faces) and pyramid/wedge cells.
  CellList cells;
  std::vector<Vec3> pts = {{0, 0, 0},       {2, 0, 0},       {2, 2, 0},
                           {0, 2, 0},       {0.5, 0.5, 1.3}, {1.5, 0.5, 1.3},
                           {1.5, 1.5, 1.3}, {0.5, 1.5, 1.3}, {0.9, 1.1, 2.5}};
  cells.add(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  cells.add(CellType::pyramid, {4, 5, 6, 7, 8});
  std::vector<Patch> patches = {{"walls", PatchKind::wall, ParticleInteraction::block, 0, 0}};
  const Mesh m =
      build_mesh_from_cells(3, pts, cells, patches, [](std::span<const Index>) { return 0; });
  expect_exact(m, "frustum + pyramid");
  // Hexagonal prism: two hexagonal (general polygon) faces.
  std::vector<Vec3> hp;
  for (int layer = 0; layer < 2; ++layer) {
    for (int k = 0; k < 6; ++k) {
      const Real t = k * 3.14159265358979323846 / 3;
      hp.emplace_back(1.2 * std::cos(t) + 0.3, std::sin(t), 1.5 * layer + 0.2);
    }
  }
  std::vector<std::vector<Index>> faces = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for (Index k = 0; k < 6; ++k) {
    faces.push_back({k, Index((k + 1) % 6), Index((k + 1) % 6 + 6), Index(k + 6)});
  }
  const Mesh prism =
      Mesh::from_topology(3, hp, faces, std::vector<Index>(8, 0), {},
                          {{"walls", PatchKind::wall, ParticleInteraction::block, 0, 8}}, {});
  expect_exact(prism, "hexagonal prism");
}

TEST(FaceQuadrature, RejectsBadDegree) {
  const Mesh m = make_channel_2d({1.0, 1.0, 2, 2});
  EXPECT_THROW(face_quadrature(m, 0), InputError);
  EXPECT_THROW(face_quadrature(m, 4), InputError);
}

}  // namespace
}  // namespace frazil::mesh
