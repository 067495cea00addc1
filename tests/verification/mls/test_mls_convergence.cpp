// Convergence of the MLS approximation (method.md §1.1: derivatives of order k of a
// degree-p approximant converge as O(h^(p+1−k))). Nodes carry point values of a smooth
// function; each node owns one evaluation point placed at random within ±h/2 of it
// (a stand-in for face Gauss points / particle positions). RMS errors of the value,
// gradient and Hessian over all evaluation points (boundary included, one-sided
// stencils enlarged by 50 %) on 4 refinements; the least-squares order must be at least
// p + 1 (value), p (gradient) and p − 1 (Hessian, p ≥ 2), minus kFitMargin = 0.1.
//
// Why a margin: the asymptotic orders are exactly p + 1 − k, so the least-squares slope
// of 4 meshes of a random cloud scatters around the nominal value (±0.05–0.1 measured,
// e.g. 2D p = 2 interior gradients 1.98, 2.07, 1.99 pairwise); on top, the RMS mixes
// boundary and interior points with different error constants whose shares change with
// h (3D p = 1 simplex: interior 1.00, boundary 1.04, together 0.97). A gate at exactly
// the nominal order would fail on a fair share of seeds; 0.1 is still far stricter than
// the project's fluid gates (nominal − 0.3, method.md §1.12) and catches any loss of one
// order. Measured orders are listed in docs/validation/mls.md.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <string>

#include "../../unit/mls/point_sets.hpp"
#include "common/convergence.hpp"
#include "mls/mls_operator.hpp"

namespace frazil::mls {
namespace {

using testing::CloudKind;
constexpr Real kPi = 3.14159265358979323846;
constexpr Real kFitMargin = 0.1;

// u = sin(πx) cos(πy) (· cos(πz/2 + 0.3) in 3D), its gradient and Hessian.
struct Exact {
  int dim;
  Real value(const Vec3& x) const { return sx(x) * cy(x) * gz(x); }
  Vec3 grad(const Vec3& x) const {
    return {kPi * std::cos(kPi * x.x()) * cy(x) * gz(x),
            -kPi * sx(x) * std::sin(kPi * x.y()) * gz(x), dim == 3 ? sx(x) * cy(x) * dgz(x) : 0.0};
  }
  // Packed like the basis: 2D xx, xy, yy; 3D xx, xy, xz, yy, yz, zz.
  std::vector<Real> hess(const Vec3& x) const {
    const Real s = sx(x), c = cy(x), dsx = kPi * std::cos(kPi * x.x()),
               dcy = -kPi * std::sin(kPi * x.y());
    const Real xx = -kPi * kPi * s * c, yy = -kPi * kPi * s * c;
    if (dim == 2) return {xx, dsx * dcy, yy};
    const Real g = gz(x), dg = dgz(x), ddg = -0.25 * kPi * kPi * g;
    return {xx * g, dsx * dcy * g, dsx * c * dg, yy * g, s * dcy * dg, s * c * ddg};
  }
  Real sx(const Vec3& x) const { return std::sin(kPi * x.x()); }
  Real cy(const Vec3& x) const { return std::cos(kPi * x.y()); }
  Real gz(const Vec3& x) const { return dim == 3 ? std::cos(0.5 * kPi * x.z() + 0.3) : 1.0; }
  Real dgz(const Vec3& x) const {
    return dim == 3 ? -0.5 * kPi * std::sin(0.5 * kPi * x.z() + 0.3) : 0.0;
  }
};

struct Errors {
  Real value = 0, grad = 0, hess = 0;
};

Errors errors_on(int dim, int p, CloudKind cloud_kind, int n, const KernelParams& kernel,
                 DerivativeMode mode, MlsStats* stats_out = nullptr) {
  const auto cloud = testing::make_cloud(dim, cloud_kind, n, 17 + n);
  const Real h = 1.0 / n;
  std::mt19937 rng(100 + n);
  std::uniform_real_distribution<Real> u(-0.5 * h, 0.5 * h);
  std::vector<Vec3> eval = cloud;
  std::vector<std::uint8_t> near(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < dim; ++k) {
      eval[i][k] = std::clamp(eval[i][k] + u(rng), 0.0, 1.0);
      near[i] |= cloud[i][k] < h || cloud[i][k] > 1.0 - h;
    }
  }
  StencilBuilder builder(dim, cloud);
  StencilOptions so;
  so.dim = dim;
  so.degree = p;
  const Stencils st = builder.build(cloud, so, near);
  OperatorOptions oo;
  oo.shape.dim = dim;
  oo.shape.degree = p;
  oo.shape.max_derivative = 2;
  oo.shape.mode = mode;
  oo.shape.kernel = kernel;
  std::vector<Index> owner(cloud.size());
  std::iota(owner.begin(), owner.end(), 0);
  const MlsOperator op = build_operator(builder, st, cloud, eval, owner, oo);
  if (stats_out) *stats_out = op.stats();

  const Exact ex{dim};
  std::vector<Real> f(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) f[i] = ex.value(cloud[i]);
  const std::size_t nr = eval.size();
  const int nh = dim * (dim + 1) / 2;
  std::vector<Real> val(nr), grad(nr * dim), hess(nr * nh);
  op.apply_value(f, val);
  op.apply_gradient(f, grad);
  op.apply_hessian(f, hess);
  Errors e;
  for (std::size_t r = 0; r < nr; ++r) {
    const Vec3& x = eval[r];
    e.value += std::pow(val[r] - ex.value(x), 2);
    const Vec3 g = ex.grad(x);
    for (int k = 0; k < dim; ++k) e.grad += std::pow(grad[r * dim + k] - g[k], 2);
    const std::vector<Real> hx = ex.hess(x);
    for (int c = 0; c < nh; ++c) e.hess += std::pow(hess[r * nh + c] - hx[c], 2);
  }
  e.value = std::sqrt(e.value / nr);
  e.grad = std::sqrt(e.grad / nr);
  e.hess = std::sqrt(e.hess / nr);
  return e;
}

struct Case {
  int dim;
  int degree;
  CloudKind cloud;
  KernelParams kernel;
  DerivativeMode mode;
  std::string label;
};

class MlsConvergence : public ::testing::TestWithParam<Case> {};

TEST_P(MlsConvergence, ObservedOrders) {
  const Case c = GetParam();
  // Simplex clouds hold 2 (2D) or 6 (3D) points per square / cube: coarser n in 3D.
  const std::vector<int> sizes = c.dim == 2                      ? std::vector<int>{8, 16, 32, 64}
                                 : c.cloud == CloudKind::simplex ? std::vector<int>{4, 6, 8, 11}
                                                                 : std::vector<int>{5, 8, 11, 15};
  frazil::testing::ConvergenceStudy sv, sg, sh;
  for (int n : sizes) {
    MlsStats stats;
    const Errors e = errors_on(c.dim, c.degree, c.cloud, n, c.kernel, c.mode, &stats);
    EXPECT_TRUE(stats.all_at_requested_degree()) << "n = " << n;
    sv.add(1.0 / n, e.value);
    sg.add(1.0 / n, e.grad);
    sh.add(1.0 / n, e.hess);
  }
  const std::string name = c.label;
  std::cout << sv.table(name + " value") << sg.table(name + " gradient")
            << sh.table(name + " hessian");
  RecordProperty("order_value", std::to_string(sv.order()));
  RecordProperty("order_gradient", std::to_string(sg.order()));
  RecordProperty("order_hessian", std::to_string(sh.order()));
  EXPECT_GE(sv.order(), c.degree + 1.0 - kFitMargin) << sv.table(name + " value");
  EXPECT_GE(sg.order(), c.degree + 0.0 - kFitMargin) << sg.table(name + " gradient");
  if (c.degree >= 2) {
    EXPECT_GE(sh.order(), c.degree - 1.0 - kFitMargin) << sh.table(name + " hessian");
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  const KernelParams def;
  for (int dim : {2, 3}) {
    for (int p : {1, 2, 3}) {
      for (CloudKind cl : {CloudKind::structured, CloudKind::jittered, CloudKind::simplex}) {
        out.push_back(
            {dim, p, cl, def, DerivativeMode::full,
             std::to_string(dim) + "d_p" + std::to_string(p) + "_" + testing::cloud_name(cl)});
      }
    }
  }
  // Diffuse derivatives and kernel variants (κ sensitivity) on the jittered 2D cloud.
  for (int p : {1, 2, 3}) {
    const std::string base = "2d_p" + std::to_string(p) + "_jittered";
    out.push_back({2, p, CloudKind::jittered, def, DerivativeMode::diffuse, base + "_diffuse"});
    for (Real kappa : {2.0, 4.0}) {
      KernelParams k;
      k.kappa = kappa;
      out.push_back({2, p, CloudKind::jittered, k, DerivativeMode::full,
                     base + "_kappa" + std::to_string(static_cast<int>(kappa))});
    }
    KernelParams spline;
    spline.kind = KernelKind::cubic_spline;
    out.push_back({2, p, CloudKind::jittered, spline, DerivativeMode::full, base + "_spline"});
    KernelParams tensor;
    tensor.kind = KernelKind::exponential_tensor;
    out.push_back({2, p, CloudKind::jittered, tensor, DerivativeMode::full, base + "_tensor"});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Mls, MlsConvergence, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });

}  // namespace
}  // namespace frazil::mls
