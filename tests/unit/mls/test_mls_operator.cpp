// Precomputed MLS operators (mls_operator.hpp): partition of unity and vanishing
// derivative sums on every row, apply_* equal to the row-by-row sums, reproduction
// through the operator with Dirichlet boundary points as extra nodes, the QR path,
// and the fallback chain of method.md §1.5 on degenerate stencils (collinear, too
// few, coincident points, evaluation point outside every support): no NaN, counted.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "core/error.hpp"
#include "mls/mls_operator.hpp"
#include "point_sets.hpp"

namespace frazil::mls {
namespace {

using testing::CloudKind;

std::vector<Index> iota(std::size_t n) {
  std::vector<Index> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

// Each node's own point, moved by a random fraction of the spacing (Gauss-point-like).
std::vector<Vec3> offset_points(const std::vector<Vec3>& cloud, int dim, Real h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-0.5 * h, 0.5 * h);
  std::vector<Vec3> out = cloud;
  for (Vec3& x : out) {
    x.x() += u(rng);
    x.y() += u(rng);
    if (dim == 3) x.z() += u(rng);
  }
  return out;
}

bool all_finite(const MlsOperator& op) {
  for (Index nz = 0; nz < op.n_nonzeros(); ++nz) {
    for (int c = 0; c < op.n_components(); ++c) {
      if (!std::isfinite(op.coefficient(nz, c))) return false;
    }
  }
  return true;
}

TEST(MlsOperator, PartitionOfUnityAndDerivativeSums) {
  for (int dim : {2, 3}) {
    const int n = dim == 2 ? 12 : 6;
    const auto cloud = testing::make_cloud(dim, CloudKind::jittered, n, 9);
    const auto eval = offset_points(cloud, dim, 1.0 / n, 4);
    StencilBuilder builder(dim, cloud);
    for (int p : {1, 2, 3}) {
      for (DerivativeMode mode : {DerivativeMode::full, DerivativeMode::diffuse}) {
        StencilOptions so;
        so.dim = dim;
        so.degree = p;
        const Stencils st = builder.build(cloud, so);
        OperatorOptions oo;
        oo.shape.dim = dim;
        oo.shape.degree = p;
        oo.shape.max_derivative = 3;
        oo.shape.mode = mode;
        const MlsOperator op = build_operator(builder, st, cloud, eval, iota(cloud.size()), oo);
        EXPECT_TRUE(op.stats().all_at_requested_degree());
        EXPECT_EQ(op.stats().n_points, static_cast<std::int64_t>(eval.size()));
        for (Index r = 0; r < op.n_rows(); ++r) {
          for (int c = 0; c < op.n_components(); ++c) {
            Real sum = 0.0, abs_sum = 0.0;
            for (Index nz = op.offsets()[r]; nz < op.offsets()[r + 1]; ++nz) {
              sum += op.coefficient(nz, c);
              abs_sum += std::abs(op.coefficient(nz, c));
            }
            EXPECT_NEAR(sum, c == 0 ? 1.0 : 0.0, 1e-12 * std::max(1.0, abs_sum))
                << "dim " << dim << " p " << p << " row " << r << " component " << c;
          }
        }
      }
    }
  }
}

TEST(MlsOperator, ApplyEqualsRowSums) {
  const auto cloud = testing::make_cloud(3, CloudKind::simplex, 3);
  StencilBuilder builder(3, cloud);
  StencilOptions so;
  so.dim = 3;
  so.degree = 2;
  const Stencils st = builder.build(cloud, so);
  OperatorOptions oo;
  oo.shape.dim = 3;
  oo.shape.degree = 2;
  oo.shape.max_derivative = 2;
  const MlsOperator op = build_operator(builder, st, cloud, cloud, iota(cloud.size()), oo);
  std::vector<Real> u(cloud.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::sin(3.0 * cloud[i].x()) + cloud[i].z();
  const Index nr = op.n_rows();
  std::vector<Real> val(nr), grad(nr * 3), hess(nr * 6), dz(nr);
  op.apply_value(u, val);
  op.apply_gradient(u, grad);
  op.apply_hessian(u, hess);
  op.apply(3, u, dz);
  for (Index r = 0; r < nr; ++r) {
    Real ref[10] = {};
    for (Index nz = op.offsets()[r]; nz < op.offsets()[r + 1]; ++nz) {
      for (int c = 0; c < 10; ++c) ref[c] += op.coefficient(nz, c) * u[op.column(nz)];
    }
    EXPECT_DOUBLE_EQ(val[r], ref[0]);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(grad[r * 3 + k], ref[1 + k]);
    for (int h = 0; h < 6; ++h) EXPECT_DOUBLE_EQ(hess[r * 6 + h], ref[4 + h]);
    EXPECT_DOUBLE_EQ(dz[r], ref[3]);
  }
  std::vector<Real> short_field(3);
  EXPECT_THROW(op.apply_value(short_field, val), InputError);
  EXPECT_THROW(op.apply(10, u, val), InputError);
}

TEST(MlsOperator, BoundaryPointsCarryingValuesReproduceQuadratics) {
  // Nodes = cell centres; extra nodes = points on the four walls with the exact value.
  const int n = 8;
  const auto cloud = testing::make_cloud(2, CloudKind::jittered, n, 2);
  std::vector<Vec3> wall;
  for (int i = 0; i < n; ++i) {
    const Real s = (i + 0.5) / n;
    wall.emplace_back(s, 0.0, 0.0);
    wall.emplace_back(s, 1.0, 0.0);
    wall.emplace_back(0.0, s, 0.0);
    wall.emplace_back(1.0, s, 0.0);
  }
  StencilBuilder builder(2, cloud, wall);
  std::vector<std::uint8_t> near(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3& x = cloud[i];
    near[i] = x.x() < 1.0 / n || x.x() > 1 - 1.0 / n || x.y() < 1.0 / n || x.y() > 1 - 1.0 / n;
  }
  StencilOptions so;
  so.degree = 2;
  const Stencils st = builder.build(cloud, so, near);
  // Evaluate on the wall points themselves, owned by their nearest cell.
  std::vector<Index> owner;
  for (const Vec3& w : wall) owner.push_back(testing::brute_knn(cloud, w, 1)[0]);
  OperatorOptions oo;
  oo.shape.degree = 2;
  oo.shape.max_derivative = 2;
  const MlsOperator op = build_operator(builder, st, cloud, wall, owner, oo);
  ASSERT_EQ(op.n_columns(), builder.n_total());
  Index n_with_extra = 0;
  for (Index r = 0; r < op.n_rows(); ++r) {
    for (Index id : op.row_columns(r)) n_with_extra += id >= builder.n_nodes();
  }
  EXPECT_GT(n_with_extra, 0);
  auto f = [](const Vec3& x) {
    return 1.0 + 2.0 * x.x() - x.y() + 3.0 * x.x() * x.y() - x.y() * x.y();
  };
  std::vector<Real> u(builder.n_total());
  for (Index id = 0; id < builder.n_total(); ++id) u[id] = f(builder.position(id));
  std::vector<Real> val(op.n_rows()), grad(op.n_rows() * 2), hess(op.n_rows() * 3);
  op.apply_value(u, val);
  op.apply_gradient(u, grad);
  op.apply_hessian(u, hess);
  for (Index r = 0; r < op.n_rows(); ++r) {
    const Vec3& x = wall[r];
    EXPECT_NEAR(val[r], f(x), 1e-10 * std::max(1.0, std::abs(f(x))));
    EXPECT_NEAR(grad[2 * r], 2.0 + 3.0 * x.y(), 1e-10 * 5);
    EXPECT_NEAR(grad[2 * r + 1], -1.0 + 3.0 * x.x() - 2.0 * x.y(), 1e-10 * 5);
    EXPECT_NEAR(hess[3 * r], 0.0, 1e-10);
    EXPECT_NEAR(hess[3 * r + 1], 3.0, 1e-10 * 3);
    EXPECT_NEAR(hess[3 * r + 2], -2.0, 1e-10 * 2);
  }
}

TEST(MlsOperator, QrPathGivesTheCholeskyResult) {
  const auto cloud = testing::make_cloud(2, CloudKind::jittered, 8, 6);
  StencilBuilder builder(2, cloud);
  StencilOptions so;
  so.degree = 3;
  const Stencils st = builder.build(cloud, so);
  OperatorOptions oo;
  oo.shape.degree = 3;
  oo.shape.max_derivative = 2;
  const MlsOperator chol = build_operator(builder, st, cloud, cloud, iota(cloud.size()), oo);
  oo.shape.pivot_rel_min = 0.99;  // rejects every Cholesky factorisation
  const MlsOperator qr = build_operator(builder, st, cloud, cloud, iota(cloud.size()), oo);
  EXPECT_EQ(chol.stats().n_qr, 0);
  EXPECT_EQ(qr.stats().n_qr, static_cast<std::int64_t>(cloud.size()));
  EXPECT_TRUE(qr.stats().all_at_requested_degree());
  ASSERT_EQ(chol.n_nonzeros(), qr.n_nonzeros());
  for (Index nz = 0; nz < chol.n_nonzeros(); ++nz) {
    for (int c = 0; c < chol.n_components(); ++c) {
      const Real a = chol.coefficient(nz, c), b = qr.coefficient(nz, c);
      EXPECT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(a)));
    }
  }
}

// Degenerate stencils: the fallback chain and its counters.
MlsOperator build_simple(const std::vector<Vec3>& cloud, const std::vector<Vec3>& eval, int p,
                         Index k, std::vector<Index> owners = {}) {
  StencilBuilder builder(2, cloud);
  StencilOptions so;
  so.degree = p;
  so.k = k;
  const Stencils st = builder.build(cloud, so);
  OperatorOptions oo;
  oo.shape.degree = p;
  oo.shape.max_derivative = 2;
  if (owners.empty()) owners = iota(eval.size());
  return build_operator(builder, st, cloud, eval, owners, oo);
}

TEST(MlsOperatorFallback, CollinearPointsLowerTheDegree) {
  std::vector<Vec3> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(0.05 * i, 0.1 * 0.05 * i, 0.0);
  const MlsOperator op = build_simple(line, line, 1, 0);
  EXPECT_TRUE(all_finite(op));
  const auto n = static_cast<std::int64_t>(line.size());
  EXPECT_EQ(op.stats().n_enlarged, n);        // tried 9 → 14 nodes first
  EXPECT_EQ(op.stats().n_degree_lowered, n);  // then Shepard
  EXPECT_EQ(op.stats().n_nearest, 0);
  EXPECT_EQ(
      describe(op.stats()).rfind("20 points: 0 QR, 20 enlarged, 20 degree lowered, 0 nearest", 0),
      0u);
  for (Index r = 0; r < op.n_rows(); ++r) {
    EXPECT_EQ(op.row_degree(r), 0);
    EXPECT_EQ(op.row_columns(r).size(), 14u);
    Real sum = 0.0;
    for (Index nz = op.offsets()[r]; nz < op.offsets()[r + 1]; ++nz) sum += op.coefficient(nz, 0);
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(MlsOperatorFallback, TooSmallStencilIsEnlarged) {
  // k = 2 < m = 3 for p = 1: enlarging to 3 nearest nodes is enough on a grid.
  const auto cloud = testing::make_cloud(2, CloudKind::jittered, 6, 1);
  const MlsOperator op = build_simple(cloud, cloud, 1, 2);
  EXPECT_TRUE(all_finite(op));
  EXPECT_EQ(op.stats().n_enlarged, static_cast<std::int64_t>(cloud.size()));
  EXPECT_EQ(op.stats().n_degree_lowered, 0);
  std::vector<Real> u(cloud.size()), val(cloud.size()), grad(2 * cloud.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = 2.0 - cloud[i].x() + 4.0 * cloud[i].y();
  op.apply_value(u, val);
  op.apply_gradient(u, grad);
  for (std::size_t i = 0; i < u.size(); ++i) {
    EXPECT_EQ(op.row_degree(static_cast<Index>(i)), 1);
    EXPECT_NEAR(val[i], u[i], 1e-10 * 5);
    EXPECT_NEAR(grad[2 * i], -1.0, 1e-9);
    EXPECT_NEAR(grad[2 * i + 1], 4.0, 1e-9);
  }
}

TEST(MlsOperatorFallback, TooFewPointsInTheCloud) {
  const std::vector<Vec3> two = {Vec3(0, 0, 0), Vec3(1, 0.5, 0)};
  const MlsOperator op = build_simple(two, two, 2, 0);
  EXPECT_TRUE(all_finite(op));
  EXPECT_EQ(op.stats().n_enlarged, 0);  // nothing to add
  EXPECT_EQ(op.stats().n_degree_lowered, 2);
  EXPECT_EQ(op.row_degree(0), 0);
}

TEST(MlsOperatorFallback, CoincidentPoints) {
  // Every grid point duplicated: M stays regular, the result is the plain one.
  const auto cloud = testing::make_cloud(2, CloudKind::jittered, 6, 8);
  std::vector<Vec3> doubled = cloud;
  doubled.insert(doubled.end(), cloud.begin(), cloud.end());
  const MlsOperator op = build_simple(doubled, cloud, 1, 18);
  EXPECT_TRUE(all_finite(op));
  EXPECT_TRUE(op.stats().all_at_requested_degree());
  // All points at one location: h = 0, no basis beyond the constant can be fitted.
  const std::vector<Vec3> same(10, Vec3(0.3, 0.3, 0.0));
  const MlsOperator deg = build_simple(same, same, 1, 0);
  EXPECT_TRUE(all_finite(deg));
  EXPECT_EQ(deg.stats().n_degree_lowered, 10);
  EXPECT_EQ(deg.row_degree(0), 0);
}

TEST(MlsOperatorFallback, OutsideEverySupportFallsBackToNearest) {
  const auto cloud = testing::make_cloud(2, CloudKind::structured, 5);
  const std::vector<Vec3> far = {Vec3(10.0, 10.0, 0.0)};
  const MlsOperator op = build_simple(cloud, far, 1, 0, {0});
  EXPECT_TRUE(all_finite(op));
  EXPECT_EQ(op.stats().n_nearest, 1);
  EXPECT_EQ(op.row_degree(0), -1);
  Real sum = 0.0;
  for (Index nz = 0; nz < op.n_nonzeros(); ++nz) sum += op.coefficient(nz, 0);
  EXPECT_DOUBLE_EQ(sum, 1.0);
}

TEST(MlsOperator, BadInputThrows) {
  const auto cloud = testing::make_cloud(2, CloudKind::structured, 4);
  StencilBuilder builder(2, cloud);
  const Stencils st = builder.build(cloud, StencilOptions{});
  OperatorOptions oo;
  const std::vector<Index> wrong_owner(cloud.size(), 99);
  EXPECT_THROW(build_operator(builder, st, cloud, cloud, wrong_owner, oo), InputError);
  EXPECT_THROW(build_operator(builder, st, cloud, cloud, iota(3), oo), InputError);
  oo.shape.dim = 3;
  EXPECT_THROW(build_operator(builder, st, cloud, cloud, iota(cloud.size()), oo), InputError);
  oo = OperatorOptions{};
  oo.shape.degree = 5;
  EXPECT_THROW(build_operator(builder, st, cloud, cloud, iota(cloud.size()), oo), InputError);
}

}  // namespace
}  // namespace frazil::mls
