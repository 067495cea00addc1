// TetFaceMean (tet_face_mean.hpp), the face-mean correction of the order-1 face velocity on
// tetrahedra. For a quadratic u, with exact cell averages and face-centroid boundary values:
// the average-consistent Hessian fit is exact in every cell (wall cells included); linear
// interpolation of the cell averages plus the correction is the linear interpolation of the
// centroid point values plus the face-mean offset <u>_f - u(x_f) (face means from the 3-point
// edge-midpoint triangle rule, exact for quadratics; cell averages from the 4-point degree-2
// tetrahedron rule, independent of the code's moments); the corrected centroid rule conserves
// mass on the Kuhn tets where the plain one is off by +-1/18 (test_manufactured_3d.cpp,
// FaceCentroidFluxRuleOnTetsIsNotConservative); the viscous correction turns the two-point
// gradient flux of the cell averages into grad u(x_f) . S_f. Nothing is set up on hexes or in 2D.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "../mesh/mesh_test_helpers.hpp"
#include "fluid/fv_geometry.hpp"
#include "fluid/gradient.hpp"
#include "fluid/tet_face_mean.hpp"

namespace frazil::fluid {
namespace {

const Mat3 kH = (Mat3() << 1.3, -0.4, 0.7, -0.4, -2.1, 0.25, 0.7, 0.25, 0.9).finished();
const Vec3 kG(0.3, -1.1, 2.0);

Real quadratic(const Vec3& x) {
  return 0.6 + kG.dot(x) + 0.5 * x.dot(kH * x);
}

// 4-point degree-2 rule on a tetrahedron (weights 1/4).
Real tet_average(const mesh::Mesh& m, Index c) {
  const auto cp = m.cell_points(c);
  const Real a = 0.5854101966249685, b = 0.1381966011250105;
  Vec3 sum = Vec3::Zero();
  for (const Index q : cp) sum += m.points()[q];
  Real avg = 0.0;
  for (const Index q : cp) avg += 0.25 * quadratic(b * sum + (a - b) * m.points()[q]);
  return avg;
}

// Edge-midpoint rule on a triangle face (exact for quadratics).
Real face_mean(const mesh::Mesh& m, Index f, Real (*u)(const Vec3&)) {
  const auto fp = m.face_points(f);
  Real s = 0.0;
  for (std::size_t k = 0; k < 3; ++k)
    s += u(0.5 * (m.points()[fp[k]] + m.points()[fp[(k + 1) % 3]]));
  return s / 3.0;
}

struct KuhnBox {
  mesh::Mesh mesh;
  FvGeometry geom;
  std::vector<Real> cells, bnd;
};

// jitter > 0: interior points moved by up to jitter in each direction (seeded), so the tets are
// no longer the six Kuhn shapes.
KuhnBox kuhn_box(Index n, Real jitter = 0.0) {
  mesh::Mesh box =
      mesh::make_box_3d({Vec3(-0.4, 0.1, 0.0), Vec3(0.8, 1.0, 1.3), n, n, n, true, std::nullopt});
  if (jitter > 0.0) box = mesh::testing::jittered(box, jitter, 11);
  KuhnBox s{std::move(box), {}, {}, {}};
  s.geom = build_fv_geometry(s.mesh);
  const mesh::Mesh& m = s.mesh;
  for (Index c = 0; c < m.n_cells(); ++c) s.cells.push_back(tet_average(m, c));
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) {
    s.bnd.push_back(quadratic(m.face_centroid(f)));
  }
  return s;
}

// The Kuhn box and a jittered one (interior points moved by up to 0.06, h = 0.3-0.33).
constexpr Real kJitter = 0.06;

TEST(TetFaceMean, HessianExactForQuadraticCellAverages) {
  for (const Real jitter : {0.0, kJitter}) {
    const KuhnBox s = kuhn_box(4, jitter);
    const mesh::Mesh& m = s.mesh;
    const LeastSquaresGradient ls(m, std::vector<unsigned char>(m.n_boundary_faces(), 1));
    const TetFaceMean fm(m, s.geom, ls);
    ASSERT_FALSE(fm.empty());
    EXPECT_EQ(static_cast<Index>(fm.faces().size()), m.n_internal_faces());
    std::vector<Mat3> hess(static_cast<std::size_t>(m.n_cells()));
    std::vector<Vec3> grad(static_cast<std::size_t>(m.n_cells()));
    fm.fit(s.cells, s.bnd, grad, hess);
    for (Index c = 0; c < m.n_cells(); ++c) {
      EXPECT_LT((hess[c] - kH).norm(), 1e-9) << c;
      EXPECT_LT((grad[c] - (kG + kH * m.cell_centroid(c))).norm(), 1e-10) << c;
    }
    // Point values at the centroids instead of cell averages: the fit is then off by O(1).
    std::vector<Real> points;
    for (Index c = 0; c < m.n_cells(); ++c) points.push_back(quadratic(m.cell_centroid(c)));
    fm.fit(points, s.bnd, grad, hess);
    Real worst = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) worst = std::max(worst, (hess[c] - kH).norm());
    EXPECT_GT(worst, 0.05);
  }
}

// The corrections set up on the box and fitted to its cell averages (Dirichlet walls).
struct FittedBox {
  TetFaceMean face_mean;
  std::vector<Vec3> grad;
  std::vector<Mat3> hess;
};
FittedBox fit_box(const KuhnBox& s) {
  const mesh::Mesh& m = s.mesh;
  const LeastSquaresGradient ls(m, std::vector<unsigned char>(m.n_boundary_faces(), 1));
  FittedBox fit{TetFaceMean(m, s.geom, ls),
                std::vector<Vec3>(static_cast<std::size_t>(m.n_cells())),
                std::vector<Mat3>(static_cast<std::size_t>(m.n_cells()))};
  fit.face_mean.fit(s.cells, s.bnd, fit.grad, fit.hess);
  return fit;
}

TEST(TetFaceMean, CorrectedInterpolationGivesFaceMeanOffset) {
  for (const Real jitter : {0.0, kJitter}) {
    const KuhnBox s = kuhn_box(3, jitter);
    const mesh::Mesh& m = s.mesh;
    const FittedBox fit = fit_box(s);
    // grad_ls = 0: du is then the whole correction (skewness, Hermite, face mean) with the fitted
    // gradients, and the corrected linear interpolation of the cell averages is the face mean.
    const std::vector<Vec3> zero(static_cast<std::size_t>(m.n_cells()), Vec3::Zero());
    std::vector<Vec3> du(static_cast<std::size_t>(m.n_internal_faces()), Vec3::Zero());
    fit.face_mean.add_face_terms(1, zero, fit.grad, fit.hess, du);
    Real worst_plain = 0.0;
    for (Index f = 0; f < m.n_internal_faces(); ++f) {
      const Index P = m.owner(f), N = m.neighbour(f);
      const Real w = s.geom.weight[f];
      const Real plain = w * s.cells[P] + (1.0 - w) * s.cells[N];
      const Real mean = face_mean(m, f, quadratic);
      EXPECT_NEAR(plain + du[f][1], mean, 1e-12) << f;
      EXPECT_EQ(du[f][0], 0.0);
      worst_plain = std::max(worst_plain, std::abs(plain - mean));
    }
    EXPECT_GT(worst_plain, 1e-3);  // the correction is not trivially zero
  }
}

// The viscous counterpart: with grad_ls = 0 the order-1 face gradient flux is coeff (u_N - u_P)
// (momentum_predictor.cpp) and the correction must make it grad u(x_f) . S_f; the transpose part
// (grad_ls^T S = 0 here) must become S_1 grad u_1(x_f) in every component for the field in
// component 1.
TEST(TetFaceMean, ViscousCorrectionGivesCentroidGradientFlux) {
  for (const Real jitter : {0.0, kJitter}) {
    const KuhnBox s = kuhn_box(3, jitter);
    const mesh::Mesh& m = s.mesh;
    const FittedBox fit = fit_box(s);
    const std::vector<Vec3> zero(static_cast<std::size_t>(m.n_cells()), Vec3::Zero());
    for (const bool transpose : {false, true}) {
      std::vector<Vec3> dv(static_cast<std::size_t>(m.n_internal_faces()), Vec3::Zero());
      fit.face_mean.add_viscous_terms(1, zero, fit.grad, fit.hess, transpose, dv);
      Real worst_plain = 0.0;
      for (Index f = 0; f < m.n_internal_faces(); ++f) {
        const Vec3& S = m.face_area_vector(f);
        const Vec3 gf = kG + kH * m.face_centroid(f);  // grad u(x_f)
        const Real plain = s.geom.coeff[f] * (s.cells[m.neighbour(f)] - s.cells[m.owner(f)]);
        const Vec3 tr = transpose ? Vec3(S[1] * gf) : Vec3::Zero();
        EXPECT_NEAR(plain + dv[f][1], gf.dot(S) + tr[1], 1e-12) << f;
        EXPECT_NEAR(dv[f][0], tr[0], 1e-12) << f;
        EXPECT_NEAR(dv[f][2], tr[2], 1e-12) << f;
        worst_plain = std::max(worst_plain, std::abs(plain - gf.dot(S)));
      }
      EXPECT_GT(worst_plain, 1e-3);  // the two-point flux alone is not the centroid flux
    }
  }
}

TEST(TetFaceMean, FaceMomentMakesCentroidRuleConservativeOnKuhnTets) {
  const mesh::Mesh m =
      mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 1, 1, 1, true, std::nullopt});
  // u = (x^2, -2xy, 0): div u = 0, H(u_x) = 2 e_x e_x^T, H(u_y) = -2 (e_x e_y^T + e_y e_x^T).
  Mat3 hx = Mat3::Zero(), hy = Mat3::Zero();
  hx(0, 0) = 2.0;
  hy(0, 1) = hy(1, 0) = -2.0;
  std::vector<Real> plain(6, 0.0), corrected(6, 0.0);
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Vec3 x = m.face_centroid(f);
    const Vec3 u(x.x() * x.x(), -2.0 * x.x() * x.y(), 0.0);
    const Mat3 mf = face_second_moment(m, f);
    const Vec3 mean = u + 0.5 * Vec3(hx.cwiseProduct(mf).sum(), hy.cwiseProduct(mf).sum(), 0.0);
    const Real q0 = u.dot(m.face_area_vector(f)), q1 = mean.dot(m.face_area_vector(f));
    plain[m.owner(f)] += q0;
    corrected[m.owner(f)] += q1;
    if (f < m.n_internal_faces()) {
      plain[m.neighbour(f)] -= q0;
      corrected[m.neighbour(f)] -= q1;
    }
  }
  for (Index c = 0; c < 6; ++c) {
    EXPECT_NEAR(std::abs(plain[c]), 1.0 / 18.0, 1e-14) << c;
    EXPECT_LT(std::abs(corrected[c]), 1e-14) << c;
  }
  // Cell moment of a tetrahedron = 1/20 sum (v - c)(v - c)^T; the unit cube (hex) 1/12 I.
  const mesh::Mesh hex =
      mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 1, 1, 1, false, std::nullopt});
  EXPECT_LT((cell_second_moment(hex, 0) - Mat3::Identity() / 12.0).norm(), 1e-14);
}

TEST(TetFaceMean, NothingOnHexesOrIn2d) {
  const mesh::Mesh hex =
      mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 3, 3, 3, false, std::nullopt});
  const FvGeometry g = build_fv_geometry(hex);
  const LeastSquaresGradient grad(hex, std::vector<unsigned char>(hex.n_boundary_faces(), 1));
  EXPECT_TRUE(TetFaceMean(hex, g, grad).empty());
  const mesh::Mesh tri = mesh::make_channel_2d({2.0, 1.0, 6, 4, 1.0, true, std::nullopt});
  const FvGeometry g2 = build_fv_geometry(tri);
  const LeastSquaresGradient grad2(tri, std::vector<unsigned char>(tri.n_boundary_faces(), 1));
  EXPECT_TRUE(TetFaceMean(tri, g2, grad2).empty());
}

}  // namespace
}  // namespace frazil::fluid
