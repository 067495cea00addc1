// Polynomial bases of method.md §1.2: sizes m = C(p+d, d), component numbering,
// analytic derivatives against finite differences, and the averaged basis of §1.7
// against a Gauss-quadrature average of the point basis over a square / cube cell.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "mls/polynomial_basis.hpp"

namespace frazil::mls {
namespace {

TEST(MlsBasis, SizesAreBinomial) {
  EXPECT_EQ(basis_size(2, 0), 1);
  EXPECT_EQ(basis_size(2, 1), 3);
  EXPECT_EQ(basis_size(2, 2), 6);
  EXPECT_EQ(basis_size(2, 3), 10);
  EXPECT_EQ(basis_size(3, 1), 4);
  EXPECT_EQ(basis_size(3, 2), 10);
  EXPECT_EQ(basis_size(3, 3), 20);
  EXPECT_EQ(basis_size(2, 4), 15);
  EXPECT_EQ(basis_size(3, 4), 35);
  EXPECT_THROW(basis_size(1, 1), InputError);
  EXPECT_THROW(basis_size(2, 5), InputError);
}

TEST(MlsBasis, ComponentNumbering) {
  for (int dim : {2, 3}) {
    for (int c = 0; c < basis_size(dim, 4); ++c) {
      const auto& e = multi_index(dim, c);
      EXPECT_EQ(component_index(dim, e[0], e[1], e[2]), c);
      if (c > 0) {
        EXPECT_GE(component_order(dim, c), component_order(dim, c - 1));
      }
    }
    EXPECT_EQ(component_index(dim, 1, 0, 0), 1);
    EXPECT_EQ(component_index(dim, 0, 1, 0), 2);
    EXPECT_EQ(first_component(dim, 2), dim + 1);
  }
  EXPECT_EQ(component_index(2, 1, 1), 4);     // xy
  EXPECT_EQ(component_index(3, 0, 1, 1), 8);  // yz
  EXPECT_THROW(component_index(2, 0, 0, 1), InputError);
  EXPECT_EQ(component_index(3, 2, 2, 0), 23);  // x^2 y^2, degree 4
  EXPECT_THROW(component_index(3, 3, 2, 0), InputError);
}

TEST(MlsBasis, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  const Real eps = 1e-5;
  for (int dim : {2, 3}) {
    const int m = basis_size(dim, 3);
    const int nc = n_components(dim, 3);
    for (int t = 0; t < 5; ++t) {
      const Vec3 xi(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
      std::vector<Real> d(nc * m), val(m);
      eval_basis_derivatives(dim, 3, xi, 3, d.data());
      eval_basis(dim, 3, xi, val.data());
      for (int i = 0; i < m; ++i) EXPECT_DOUBLE_EQ(d[i], val[i]);
      // Each component c of order ≥ 1 is the central difference of a component of
      // one order lower along one axis.
      for (int c = 1; c < nc; ++c) {
        auto e = multi_index(dim, c);
        int k = 0;
        while (e[k] == 0) ++k;
        e[k] -= 1;
        const int lower = component_index(dim, e[0], e[1], e[2]);
        Vec3 step = Vec3::Zero();
        step[k] = eps;
        std::vector<Real> dp(nc * m), dm(nc * m);
        eval_basis_derivatives(dim, 3, xi + step, 3, dp.data());
        eval_basis_derivatives(dim, 3, xi - step, 3, dm.data());
        for (int i = 0; i < m; ++i) {
          const Real fd = (dp[lower * m + i] - dm[lower * m + i]) / (2 * eps);
          EXPECT_NEAR(d[c * m + i], fd, 1e-8) << "dim " << dim << " c " << c << " i " << i;
        }
      }
    }
  }
}

// Average over the box [x_j − a/2, x_j + a/2]^d of the scaled basis, by 3-point Gauss
// (exact for degree ≤ 5 per direction).
std::vector<Real> quadrature_average(int dim, int degree, const Vec3& xj, Real a, const Vec3& xI,
                                     Real h) {
  const Real g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const Real w[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  const int m = basis_size(dim, degree);
  std::vector<Real> avg(m, 0.0), p(m);
  const int nz = dim == 3 ? 3 : 1;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < nz; ++k) {
        const Vec3 x = xj + 0.5 * a * Vec3(g[i], g[j], dim == 3 ? g[k] : 0.0);
        eval_basis(dim, degree, (x - xI) / h, p.data());
        const Real wt = w[i] * w[j] * (dim == 3 ? w[k] : 1.0);
        for (int b = 0; b < m; ++b) avg[b] += wt * p[b];
      }
    }
  }
  return avg;
}

TEST(MlsBasis, AveragedBasisMatchesQuadrature) {
  for (int dim : {2, 3}) {
    const int m = basis_size(dim, 3);
    const Real a = 0.3;
    // Central moments of a box of side a: ⟨dx²⟩ = a²/12, odd moments vanish.
    std::vector<Real> mu(m, 0.0);
    mu[0] = 1.0;
    for (int c = 0; c < m; ++c) {
      const auto& e = multi_index(dim, c);
      if (component_order(dim, c) == 2 && (e[0] == 2 || e[1] == 2 || e[2] == 2)) {
        mu[c] = a * a / 12.0;
      }
    }
    const Vec3 xI(0.2, -0.1, dim == 3 ? 0.3 : 0.0);
    const Vec3 xj(0.55, 0.25, dim == 3 ? -0.15 : 0.0);
    const Real h = 0.7;
    std::vector<Real> out(m);
    eval_averaged_basis(dim, 3, (xj - xI) / h, h, mu.data(), out.data());
    const std::vector<Real> ref = quadrature_average(dim, 3, xj, a, xI, h);
    for (int i = 0; i < m; ++i) EXPECT_NEAR(out[i], ref[i], 1e-14) << "dim " << dim << " i " << i;
  }
}

}  // namespace
}  // namespace frazil::mls
