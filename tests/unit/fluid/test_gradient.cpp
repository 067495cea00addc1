// Least-squares gradient: exact for linear fields on quads and triangles (with Dirichlet
// boundary values in the stencil and without); on a smooth field second order in every cell,
// boundary cells included, on quads and split triangles, with and without Dirichlet values. A
// linear fit alone is only first order on asymmetric stencils (boundary cells, split triangles:
// Syrakos et al., Int. J. Numer. Meth. Fluids 2017); those cells use the quadratic fit.
// boundary_face_gradient: second order at boundary faces.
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

TEST_P(GradientTest, SecondOrderEverywhereOnSmoothField) {
  auto f = [](const Vec3& x) { return std::sin(2.0 * x.x()) * std::cos(3.0 * x.y()); };
  auto exact = [](const Vec3& x) {
    return Vec3(2.0 * std::cos(2.0 * x.x()) * std::cos(3.0 * x.y()),
                -3.0 * std::sin(2.0 * x.x()) * std::sin(3.0 * x.y()), 0.0);
  };
  for (const unsigned char dirichlet : {0, 1}) {
    std::vector<Real> err, err_face;
    for (const Index n : {16, 32}) {
      const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, n, n, 1.0, GetParam(), std::nullopt});
      const std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()),
                                            dirichlet);
      const LeastSquaresGradient op(m, mask);
      const FvGeometry geom = build_fv_geometry(m);
      std::vector<Real> cells(static_cast<std::size_t>(m.n_cells()));
      std::vector<Real> bnd(static_cast<std::size_t>(m.n_boundary_faces()));
      for (Index c = 0; c < m.n_cells(); ++c) cells[c] = f(m.cell_centroid(c));
      for (Index k = m.n_internal_faces(); k < m.n_faces(); ++k) {
        bnd[k - m.n_internal_faces()] = f(m.face_centroid(k));
      }
      std::vector<Vec3> grad(static_cast<std::size_t>(m.n_cells()));
      op.apply(cells, bnd, grad);
      Real e = 0.0, ef = 0.0;
      for (Index c = 0; c < m.n_cells(); ++c) {
        e = std::max(e, (grad[c] - exact(m.cell_centroid(c))).norm());
      }
      for (Index k = m.n_internal_faces(); k < m.n_faces(); ++k) {
        const Vec3 gf =
            boundary_face_gradient(m, geom, k, cells, grad, bnd[k - m.n_internal_faces()]);
        ef = std::max(ef, (gf - exact(m.face_centroid(k))).norm());
      }
      err.push_back(e);
      err_face.push_back(ef);
    }
    EXPECT_GT(std::log2(err[0] / err[1]), 1.8) << int(dirichlet) << ": " << err[0] << " " << err[1];
    EXPECT_GT(std::log2(err_face[0] / err_face[1]), 1.8)
        << int(dirichlet) << ": " << err_face[0] << " " << err_face[1];
  }
}

INSTANTIATE_TEST_SUITE_P(QuadsAndTriangles, GradientTest, ::testing::Values(false, true));

}  // namespace
}  // namespace frazil::fluid
