// Kernels of method.md §1.3: values at known points, the closed-form derivatives
// against central finite differences of W(|x_j − x|) w.r.t. x, the s = 0 limits and
// the C² continuity of the cubic spline.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "mls/kernel.hpp"
#include "mls/kernel_cubic_spline.hpp"
#include "mls/kernel_exponential.hpp"
#include "mls/kernel_tensor_product.hpp"

namespace frazil::mls {
namespace {

// W, ∇_x W, ∇²_x W at x for the node at xj (kernel.hpp formulas).
template <class K>
void eval(const K& kern, const Vec3& xj, const Vec3& x, Real& w, Vec3& g, Mat3& hess) {
  const Vec3 r = xj - x;
  const RadialWeight rw = kern(r.norm());
  w = rw.w;
  g = -rw.g1 * r;
  hess = rw.g2 * r * r.transpose() + rw.g1 * Mat3::Identity();
}

template <class K>
void check_derivatives(const K& kern, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-0.6, 0.6);
  const Vec3 xj(0.1, -0.2, 0.05);
  const Real eps = 1e-5;
  for (int t = 0; t < 50; ++t) {
    const Vec3 x = xj + Vec3(u(rng), u(rng), u(rng));
    Real w;
    Vec3 g;
    Mat3 hess;
    eval(kern, xj, x, w, g, hess);
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = eps;
      Real wp, wm;
      Vec3 gp, gm;
      Mat3 hp, hm;
      eval(kern, xj, x + e, wp, gp, hp);
      eval(kern, xj, x - e, wm, gm, hm);
      EXPECT_NEAR(g[k], (wp - wm) / (2 * eps), 1e-7) << "x = " << x.transpose();
      for (int l = 0; l < 3; ++l) {
        EXPECT_NEAR(hess(l, k), (gp[l] - gm[l]) / (2 * eps), 1e-6) << "x = " << x.transpose();
      }
    }
  }
}

TEST(MlsKernelExponential, ValuesMatchTheFormula) {
  const Real d = 2.0, kappa = 3.0;
  const ExponentialKernel k(d, kappa);
  EXPECT_DOUBLE_EQ(k(0.0).w, 1.0);
  EXPECT_NEAR(k(d).w, 0.0, 1e-15);
  EXPECT_EQ(k(d * 1.0001).w, 0.0);
  // Farthest stencil node (s = d_m / 2) for κ = 2, 3, 4: method.md quotes 0.36, 0.105, 0.018.
  EXPECT_NEAR(ExponentialKernel(d, 2.0)(1.0).w, 0.36, 0.01);
  EXPECT_NEAR(ExponentialKernel(d, 3.0)(1.0).w, 0.105, 0.001);
  EXPECT_NEAR(ExponentialKernel(d, 4.0)(1.0).w, 0.018, 0.001);
  const Real c = d / kappa, s = 0.7;
  const Real expect =
      (std::exp(-s * s / (c * c)) - std::exp(-kappa * kappa)) / (1.0 - std::exp(-kappa * kappa));
  EXPECT_NEAR(k(s).w, expect, 1e-15);
}

TEST(MlsKernelExponential, DerivativesMatchFiniteDifferences) {
  check_derivatives(ExponentialKernel(1.3, 3.0), 1);
  check_derivatives(ExponentialKernel(1.3, 2.0), 2);
}

TEST(MlsKernelExponential, FiniteAtZeroDistance) {
  const ExponentialKernel k(2.0, 3.0);
  const RadialWeight rw = k(0.0);
  // W''(0) = g1(0) from a 1D second difference of W(s) = W(|s|).
  const Real eps = 1e-4;
  const Real w2 = (k(eps).w - 2 * k(0.0).w + k(eps).w) / (eps * eps);
  EXPECT_TRUE(std::isfinite(rw.g1));
  EXPECT_NEAR(rw.g1, w2, 1e-5 * std::abs(w2));
}

TEST(MlsKernelCubicSpline, ValuesAndContinuity) {
  const Real d = 2.0;
  const CubicSplineKernel k(d);
  EXPECT_DOUBLE_EQ(k(0.0).w, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(k(0.5 * d).w, 1.0 / 6.0);  // both pieces give 1/6 at q = 1/2
  EXPECT_NEAR(k(d).w, 0.0, 1e-15);
  EXPECT_EQ(k(1.01 * d).w, 0.0);
  EXPECT_NEAR(k(0.0).g1, -8.0 / (d * d), 1e-15);  // w'(q)/q → −8
  // C¹ and C² at q = 1/2 and q = 1: W' = g1 s and W'' = g2 s² + g1 from both sides.
  for (const Real q : {0.5, 1.0}) {
    const Real lo = q * d * (1 - 1e-9), hi = q * d * (1 + 1e-9);
    const RadialWeight a = k(lo);
    const RadialWeight b = q < 1.0 ? k(hi) : RadialWeight{};
    EXPECT_NEAR(a.w, b.w, 1e-8);
    EXPECT_NEAR(a.g1 * lo, b.g1 * hi, 1e-8);
    EXPECT_NEAR(a.g2 * lo * lo + a.g1, b.g2 * hi * hi + b.g1, 1e-7);
  }
}

TEST(MlsKernelCubicSpline, DerivativesMatchFiniteDifferences) {
  check_derivatives(CubicSplineKernel(1.3), 3);
}

TEST(MlsKernelExponentialTensor, ProductOfOneDimensionalKernelsAndDerivatives) {
  const Vec3 d(1.1, 0.8, 1.4);
  const TensorProductKernel k(3, d, 3.0);
  Real w;
  Vec3 g;
  Mat3 h;
  const Vec3 r(0.3, -0.2, 0.5);
  k(r, w, g, h);
  const Real expect = ExponentialKernel(d[0], 3.0)(0.3).w * ExponentialKernel(d[1], 3.0)(0.2).w *
                      ExponentialKernel(d[2], 3.0)(0.5).w;
  EXPECT_NEAR(w, expect, 1e-15);
  // Finite differences of W(x_j − x) w.r.t. x.
  std::mt19937 rng(8);
  std::uniform_real_distribution<Real> u(-0.6, 0.6);
  const Vec3 xj(0.1, -0.2, 0.05);
  const Real eps = 1e-5;
  for (int t = 0; t < 50; ++t) {
    const Vec3 x = xj + Vec3(u(rng), u(rng), u(rng));
    k(xj - x, w, g, h);
    for (int a = 0; a < 3; ++a) {
      Vec3 e = Vec3::Zero();
      e[a] = eps;
      Real wp, wm;
      Vec3 gp, gm;
      Mat3 hp, hm;
      k(xj - x - e, wp, gp, hp);
      k(xj - x + e, wm, gm, hm);
      EXPECT_NEAR(g[a], (wp - wm) / (2 * eps), 1e-7);
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(h(b, a), (gp[b] - gm[b]) / (2 * eps), 1e-6);
    }
  }
  // Outside the support in one direction only: zero.
  k(Vec3(1.2, 0.0, 0.0), w, g, h);
  EXPECT_EQ(w, 0.0);
}

TEST(MlsKernel, NamesAndValidation) {
  EXPECT_EQ(parse_kernel_kind("exponential"), KernelKind::exponential);
  EXPECT_EQ(parse_kernel_kind("cubic_spline"), KernelKind::cubic_spline);
  EXPECT_EQ(parse_kernel_kind("exponential_tensor"), KernelKind::exponential_tensor);
  EXPECT_EQ(kernel_name(KernelKind::cubic_spline), "cubic_spline");
  EXPECT_EQ(kernel_name(KernelKind::exponential_tensor), "exponential_tensor");
  try {
    parse_kernel_kind("gauss");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exponential, cubic_spline, exponential_tensor"),
              std::string::npos);
  }
  KernelParams p;
  p.dilation = 1.0;
  EXPECT_THROW(validate(p), InputError);
  p.dilation = 2.0;
  p.kappa = -1.0;
  EXPECT_THROW(validate(p), InputError);
}

}  // namespace
}  // namespace frazil::mls
