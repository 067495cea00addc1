// Polynomial reproduction of the MLS shape functions (method.md §1.1, §1.4):
// every monomial x^α with |α| ≤ p (p = 1..3; p = 4 in 2D) and all its derivatives up to order 3
// (p = 4: order 1) (full first and second derivatives, or diffuse; third always diffuse) are
// reproduced to ≤ 1e-10
// relative (|error| ≤ 1e-10 · max(1, |exact|), monomials on the unit box are O(1)) at
// interior and boundary points of structured, 30 %-jittered and simplex-centroid clouds.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <tuple>

#include "mls/polynomial_basis.hpp"
#include "mls/shape_functions.hpp"
#include "point_sets.hpp"

namespace frazil::mls {
namespace {

using testing::CloudKind;

constexpr int kStencil[2][4] = {{9, 16, 25, 36}, {15, 30, 56, 88}};

struct Case {
  int dim;
  int degree;
  CloudKind cloud;
  DerivativeMode mode;
  KernelKind kernel;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return std::to_string(c.dim) + "d_p" + std::to_string(c.degree) + "_" +
         testing::cloud_name(c.cloud) + (c.mode == DerivativeMode::full ? "_full" : "_diffuse") +
         "_" + kernel_name(c.kernel);
}

class Reproduction : public ::testing::TestWithParam<Case> {};

// Evaluation points: random interior points, points on the boundary faces and corners.
std::vector<Vec3> evaluation_points(int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  std::vector<Vec3> pts;
  for (int i = 0; i < 6; ++i) pts.emplace_back(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
  for (int i = 0; i < 4; ++i) {  // one coordinate on the boundary
    Vec3 p(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
    p[i % dim] = (i / dim) % 2 == 0 ? 0.0 : 1.0;
    pts.push_back(p);
  }
  pts.emplace_back(0.0, 0.0, 0.0);                   // corner
  pts.emplace_back(1.0, 1.0, dim == 3 ? 1.0 : 0.0);  // opposite corner
  return pts;
}

TEST_P(Reproduction, MonomialsAndDerivatives) {
  const Case c = GetParam();
  const int n_side = c.dim == 2 ? 10 : 5;
  const std::vector<Vec3> cloud = testing::make_cloud(c.dim, c.cloud, n_side, 11);
  ShapeOptions opt;
  opt.dim = c.dim;
  opt.degree = c.degree;
  // Degree 4 serves gradients only (fluid/mls_face_reconstruction.hpp): values and first
  // derivatives.
  const int max_d = c.degree == 4 ? 1 : 3;
  opt.max_derivative = max_d;
  opt.mode = c.mode;
  opt.kernel.kind = c.kernel;
  ShapeFunctionEvaluator ev(opt);
  const int m = basis_size(c.dim, c.degree);
  const int n_comp = n_components(c.dim, max_d);
  const Real h = 1.0 / n_side;

  for (const Vec3& x : evaluation_points(c.dim, 3)) {
    // Owner = nearest node (the "cell" containing x); boundary owners get +50 % nodes.
    const Index owner = testing::brute_knn(cloud, x, 1)[0];
    const Vec3& xo = cloud[owner];
    bool near_boundary = false;
    for (int k = 0; k < c.dim; ++k) near_boundary |= xo[k] < h || xo[k] > 1.0 - h;
    const int k_nn = kStencil[c.dim - 2][c.degree - 1] * (near_boundary ? 3 : 2) / 2;
    const std::vector<Vec3> nodes = testing::gather(cloud, testing::brute_knn(cloud, xo, k_nn));
    const SolveStatus status = ev.compute(nodes, xo, x);
    ASSERT_NE(status, SolveStatus::singular) << "at " << x.transpose();

    for (int i = 0; i < m; ++i) {
      const auto& alpha = multi_index(c.dim, i);
      for (int comp = 0; comp < n_comp; ++comp) {
        const auto& beta = multi_index(c.dim, comp);
        Real approx = 0.0;
        for (int j = 0; j < ev.n_nodes(); ++j) {
          approx +=
              ev.coefficient(comp, j) * testing::monomial_derivative(alpha, {0, 0, 0}, nodes[j]);
        }
        const Real exact = testing::monomial_derivative(alpha, beta, x);
        EXPECT_NEAR(approx, exact, 1e-10 * std::max(1.0, std::abs(exact)))
            << "monomial " << i << " component " << comp << " at " << x.transpose();
      }
    }
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (int dim : {2, 3}) {
    for (int p : {1, 2, 3}) {
      for (CloudKind cl : {CloudKind::structured, CloudKind::jittered, CloudKind::simplex}) {
        for (DerivativeMode mode : {DerivativeMode::full, DerivativeMode::diffuse}) {
          cases.push_back({dim, p, cl, mode, KernelKind::exponential});
        }
      }
      cases.push_back(
          {dim, p, CloudKind::jittered, DerivativeMode::full, KernelKind::cubic_spline});
      cases.push_back(
          {dim, p, CloudKind::simplex, DerivativeMode::full, KernelKind::exponential_tensor});
    }
  }
  // Degree 4 (the quartic Gauss-point gradients of the 2D fluid p = 3 reconstruction).
  for (CloudKind cl : {CloudKind::structured, CloudKind::jittered, CloudKind::simplex}) {
    cases.push_back({2, 4, cl, DerivativeMode::full, KernelKind::exponential});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Mls, Reproduction, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace frazil::mls
