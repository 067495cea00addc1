// Least-squares gradient: exact for linear fields on quads and triangles (with Dirichlet
// boundary values in the stencil and without); on a smooth field second-order on uniform quads
// (symmetric stencil) and first-order on split triangles (asymmetric stencil: the known O(h)
// pointwise accuracy of least-squares gradients, Syrakos et al., Int. J. Numer. Meth. Fluids
// 2017 — the finite-volume solution stays second order, see the Kovasznay test).
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/gradient.hpp"

namespace frazil::fluid {
namespace {

class GradientTest : public ::testing::TestWithParam<bool> {};

TEST_P(GradientTest, ExactForLinearFields) {
  const mesh::Mesh m = mesh::make_channel_2d({2.0, 1.0, 9, 7, 1.3, GetParam(), std::nullopt});
  for (const unsigned char dirichlet : {0, 1}) {
    const std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()),
                                          dirichlet);
    const LeastSquaresGradient op(m, mask);
    const Vec3 g(0.7, -1.9, 0.0);
    auto f = [&](const Vec3& x) { return 3.0 + g.dot(x); };
    std::vector<Real> cells(static_cast<std::size_t>(m.n_cells()));
    std::vector<Real> bnd(static_cast<std::size_t>(m.n_boundary_faces()));
    for (Index c = 0; c < m.n_cells(); ++c) cells[c] = f(m.cell_centroid(c));
    for (Index f_ = m.n_internal_faces(); f_ < m.n_faces(); ++f_) {
      bnd[f_ - m.n_internal_faces()] = f(m.face_centroid(f_));
    }
    std::vector<Vec3> grad(static_cast<std::size_t>(m.n_cells()));
    op.apply(cells, bnd, grad);
    for (Index c = 0; c < m.n_cells(); ++c) EXPECT_LT((grad[c] - g).norm(), 1e-11) << c;
  }
}

TEST_P(GradientTest, SecondOrderInteriorOnSmoothField) {
  std::vector<Real> err;
  for (const Index n : {16, 32}) {
    const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, n, n, 1.0, GetParam(), std::nullopt});
    const std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()), 1);
    const LeastSquaresGradient op(m, mask);
    std::vector<Real> cells(static_cast<std::size_t>(m.n_cells()));
    std::vector<Real> bnd(static_cast<std::size_t>(m.n_boundary_faces()));
    auto f = [](const Vec3& x) { return std::sin(2.0 * x.x()) * std::cos(3.0 * x.y()); };
    for (Index c = 0; c < m.n_cells(); ++c) cells[c] = f(m.cell_centroid(c));
    for (Index k = m.n_internal_faces(); k < m.n_faces(); ++k) {
      bnd[k - m.n_internal_faces()] = f(m.face_centroid(k));
    }
    std::vector<Vec3> grad(static_cast<std::size_t>(m.n_cells()));
    op.apply(cells, bnd, grad);
    Real e = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      const Vec3& x = m.cell_centroid(c);
      if (x.x() < 0.2 || x.x() > 0.8 || x.y() < 0.2 || x.y() > 0.8) continue;
      const Vec3 ex(2.0 * std::cos(2.0 * x.x()) * std::cos(3.0 * x.y()),
                    -3.0 * std::sin(2.0 * x.x()) * std::sin(3.0 * x.y()), 0.0);
      e = std::max(e, (grad[c] - ex).norm());
    }
    err.push_back(e);
  }
  const Real expected = GetParam() ? 1.0 : 2.0;
  EXPECT_GT(std::log2(err[0] / err[1]), expected - 0.2) << err[0] << " " << err[1];
}

INSTANTIATE_TEST_SUITE_P(QuadsAndTriangles, GradientTest, ::testing::Values(false, true));

}  // namespace
}  // namespace frazil::fluid
