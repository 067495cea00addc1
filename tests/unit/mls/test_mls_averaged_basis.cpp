// "Averaged basis" MLS (method.md §1.7): when the moment matrix uses the cell averages
// ⟨p⟩_j instead of p(x_j), nodes carrying the cell averages of any polynomial of degree
// ≤ p give back that polynomial and its derivatives exactly (k-exact). Cells here are
// the rectangles / boxes of a tensor grid with random spacings, whose central moments
// are known in closed form (⟨dx²⟩ = a²/12, odd ones 0) and whose exact cell averages
// are products of 1D averages. The point-value MLS fed with the same averages must
// miss quadratics (the O(h²) perturbation the option removes).

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "mls/mls_operator.hpp"
#include "mls/polynomial_basis.hpp"
#include "point_sets.hpp"

namespace frazil::mls {
namespace {

// Average of t^e over [a, b].
Real average_1d(Real a, Real b, int e) {
  return (std::pow(b, e + 1) - std::pow(a, e + 1)) / ((e + 1) * (b - a));
}

struct Grid {
  int dim;
  std::vector<Vec3> lo, hi, centre;
};

Grid tensor_grid(int dim, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0.6, 1.4);
  std::vector<Real> coords[3];
  for (int k = 0; k < dim; ++k) {
    std::vector<Real> w(n);
    for (Real& v : w) v = u(rng);
    const Real total = std::accumulate(w.begin(), w.end(), 0.0);
    coords[k].push_back(0.0);
    for (Real v : w) coords[k].push_back(coords[k].back() + v / total);
  }
  Grid g{dim, {}, {}, {}};
  const int nz = dim == 3 ? n : 1;
  for (int kz = 0; kz < nz; ++kz) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const Vec3 a(coords[0][i], coords[1][j], dim == 3 ? coords[2][kz] : 0.0);
        const Vec3 b(coords[0][i + 1], coords[1][j + 1], dim == 3 ? coords[2][kz + 1] : 0.0);
        g.lo.push_back(a);
        g.hi.push_back(b);
        g.centre.push_back(0.5 * (a + b));
      }
    }
  }
  return g;
}

void check(int dim, int p, bool averaged) {
  const Grid g = tensor_grid(dim, dim == 2 ? 9 : 5, 21 + p);
  const auto n = static_cast<Index>(g.centre.size());
  const int m = basis_size(dim, p);
  std::vector<Real> moments(static_cast<std::size_t>(n) * m, 0.0);
  for (Index c = 0; c < n; ++c) {
    for (int i = 0; i < m; ++i) {
      const auto& e = multi_index(dim, i);
      Real v = 1.0;
      for (int k = 0; k < dim; ++k) {
        const Real half = 0.5 * (g.hi[c][k] - g.lo[c][k]);
        v *= average_1d(-half, half, e[k]);  // central moment of the box
      }
      moments[static_cast<std::size_t>(c) * m + i] = v;
    }
  }
  StencilBuilder builder(dim, g.centre);
  StencilOptions so;
  so.dim = dim;
  so.degree = p;
  // Cells touching the boundary get the +50 % stencil (method.md §1.6).
  std::vector<std::uint8_t> near(g.centre.size(), 0);
  for (Index c = 0; c < n; ++c) {
    for (int k = 0; k < dim; ++k) near[c] |= g.lo[c][k] == 0.0 || g.hi[c][k] >= 1.0 - 1e-12;
  }
  const Stencils st = builder.build(g.centre, so, near);
  std::mt19937 rng(4);
  std::vector<Vec3> eval = g.centre;
  for (Index c = 0; c < n; ++c) {
    for (int k = 0; k < dim; ++k) {
      eval[c][k] +=
          0.4 * (g.hi[c][k] - g.lo[c][k]) * std::uniform_real_distribution<Real>(-1, 1)(rng);
    }
  }
  std::vector<Index> self(g.centre.size());
  std::iota(self.begin(), self.end(), 0);
  OperatorOptions oo;
  oo.shape.dim = dim;
  oo.shape.degree = p;
  oo.shape.max_derivative = p;
  const MlsOperator op =
      build_operator(builder, st, g.centre, eval, self, oo,
                     averaged ? std::span<const Real>(moments) : std::span<const Real>());
  ASSERT_TRUE(op.stats().all_at_requested_degree())
      << "dim " << dim << " p " << p << ": enlarged " << op.stats().n_enlarged << ", lowered "
      << op.stats().n_degree_lowered << ", qr " << op.stats().n_qr;
  const int nc = op.n_components();
  Real worst_quadratic = 0.0;
  for (int i = 0; i < m; ++i) {
    const auto& alpha = multi_index(dim, i);
    std::vector<Real> ubar(n);
    for (Index c = 0; c < n; ++c) {
      Real v = 1.0;
      for (int k = 0; k < dim; ++k) v *= average_1d(g.lo[c][k], g.hi[c][k], alpha[k]);
      ubar[c] = v;
    }
    std::vector<Real> out(static_cast<std::size_t>(n) * nc);
    op.apply_block(0, nc, ubar, out);
    for (Index r = 0; r < n; ++r) {
      for (int comp = 0; comp < nc; ++comp) {
        const Real exact = testing::monomial_derivative(alpha, multi_index(dim, comp), eval[r]);
        const Real err = std::abs(out[static_cast<std::size_t>(r) * nc + comp] - exact);
        if (averaged) {
          EXPECT_LE(err, 1e-10 * std::max(1.0, std::abs(exact)))
              << "dim " << dim << " p " << p << " monomial " << i << " component " << comp;
        } else if (component_order(dim, i) == 2 && comp == 0) {
          worst_quadratic = std::max(worst_quadratic, err);
        }
      }
    }
  }
  if (!averaged) {
    EXPECT_GT(worst_quadratic, 1e-5);
  }
}

TEST(MlsAveragedBasis, ReproducesCellAveragesOfPolynomials) {
  for (int dim : {2, 3}) {
    for (int p : {1, 2, 3}) check(dim, p, true);
  }
}

TEST(MlsAveragedBasis, PointValueFormMissesQuadraticsGivenAverages) {
  for (int dim : {2, 3}) {
    for (int p : {2, 3}) check(dim, p, false);
  }
}

}  // namespace
}  // namespace frazil::mls
