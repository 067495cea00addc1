// MLS benchmarks (docs/performance/mls.md): stencil search, shape functions per cell
// centroid and per Gauss point, and one field reconstruction (sparse product), for
// degrees 1-3 in 2D and 3D on 30 %-jittered clouds of 1e4 and 1e5 points (1e6 for 2D
// p = 1; all sizes up to 1e6 with FRAZIL_BENCH_LARGE=1). Throughput only, no pass/fail.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

#include "mls/mls_operator.hpp"
#include "mls/stencil.hpp"

namespace {

using frazil::Index;
using frazil::Real;
using frazil::Vec3;
namespace mls = frazil::mls;

std::vector<Vec3> jittered_cloud(int dim, Index n_target, unsigned seed) {
  const int n = static_cast<int>(std::lround(std::pow(n_target, 1.0 / dim)));
  const Real h = 1.0 / n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> j(-0.3 * h, 0.3 * h);
  std::vector<Vec3> pts;
  const int nz = dim == 3 ? n : 1;
  for (int k = 0; k < nz; ++k) {
    for (int jj = 0; jj < n; ++jj) {
      for (int i = 0; i < n; ++i) {
        pts.emplace_back((i + 0.5) * h + j(rng), (jj + 0.5) * h + j(rng),
                         dim == 3 ? (k + 0.5) * h + j(rng) : 0.0);
      }
    }
  }
  return pts;
}

// Gauss-point stand-ins: `per_cell` points within ±h/2 of each node, owned by it.
void gauss_points(const std::vector<Vec3>& cloud, int dim, int per_cell, std::vector<Vec3>& pts,
                  std::vector<Index>& owner) {
  const Real h = std::pow(1.0 / static_cast<Real>(cloud.size()), 1.0 / dim);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(-0.5 * h, 0.5 * h);
  for (std::size_t c = 0; c < cloud.size(); ++c) {
    for (int g = 0; g < per_cell; ++g) {
      pts.push_back(cloud[c] + Vec3(u(rng), u(rng), dim == 3 ? u(rng) : 0.0));
      owner.push_back(static_cast<Index>(c));
    }
  }
}

mls::OperatorOptions operator_options(int dim, int p, int max_derivative) {
  mls::OperatorOptions oo;
  oo.shape.dim = dim;
  oo.shape.degree = p;
  oo.shape.max_derivative = max_derivative;
  return oo;
}

void BM_StencilSearch(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0)), p = static_cast<int>(state.range(1));
  const auto cloud = jittered_cloud(dim, state.range(2), 1);
  mls::StencilOptions so;
  so.dim = dim;
  so.degree = p;
  for (auto _ : state) {
    mls::StencilBuilder builder(dim, cloud);  // kd-tree build included
    mls::Stencils st = builder.build(cloud, so);
    benchmark::DoNotOptimize(st.nodes.data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(cloud.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

// Centroid rows: derivatives up to order p (what the Taylor reconstruction of §1.7 needs).
void BM_ShapeCentroid(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0)), p = static_cast<int>(state.range(1));
  const auto cloud = jittered_cloud(dim, state.range(2), 1);
  mls::StencilBuilder builder(dim, cloud);
  mls::StencilOptions so;
  so.dim = dim;
  so.degree = p;
  const mls::Stencils st = builder.build(cloud, so);
  std::vector<Index> self(cloud.size());
  std::iota(self.begin(), self.end(), 0);
  const auto oo = operator_options(dim, p, p);
  for (auto _ : state) {
    mls::MlsOperator op = mls::build_operator(builder, st, cloud, cloud, self, oo);
    benchmark::DoNotOptimize(op.n_nonzeros());
  }
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(cloud.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

// Gauss-point rows: value and gradient (viscous flux), 2 points per cell.
void BM_ShapeGauss(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0)), p = static_cast<int>(state.range(1));
  const auto cloud = jittered_cloud(dim, state.range(2), 1);
  mls::StencilBuilder builder(dim, cloud);
  mls::StencilOptions so;
  so.dim = dim;
  so.degree = p;
  const mls::Stencils st = builder.build(cloud, so);
  std::vector<Vec3> pts;
  std::vector<Index> owner;
  gauss_points(cloud, dim, 2, pts, owner);
  const auto oo = operator_options(dim, p, 1);
  for (auto _ : state) {
    mls::MlsOperator op = mls::build_operator(builder, st, cloud, pts, owner, oo);
    benchmark::DoNotOptimize(op.n_nonzeros());
  }
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(pts.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

// One gradient reconstruction at the centroids: one sparse product over all rows.
void BM_ApplyGradient(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0)), p = static_cast<int>(state.range(1));
  const auto cloud = jittered_cloud(dim, state.range(2), 1);
  mls::StencilBuilder builder(dim, cloud);
  mls::StencilOptions so;
  so.dim = dim;
  so.degree = p;
  const mls::Stencils st = builder.build(cloud, so);
  std::vector<Index> self(cloud.size());
  std::iota(self.begin(), self.end(), 0);
  const mls::MlsOperator op =
      mls::build_operator(builder, st, cloud, cloud, self, operator_options(dim, p, 1));
  std::vector<Real> u(cloud.size()), g(cloud.size() * dim);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::sin(cloud[i].x()) * cloud[i].y();
  for (auto _ : state) {
    op.apply_gradient(u, g);
    benchmark::DoNotOptimize(g.data());
    benchmark::ClobberMemory();
  }
  state.counters["rows/s"] = benchmark::Counter(static_cast<double>(op.n_rows()),
                                                benchmark::Counter::kIsIterationInvariantRate);
  state.counters["nnz/row"] = static_cast<double>(op.n_nonzeros()) / op.n_rows();
}

void sizes(benchmark::internal::Benchmark* b) {
  const bool large = std::getenv("FRAZIL_BENCH_LARGE") != nullptr;
  for (int dim : {2, 3}) {
    for (int p : {1, 2, 3}) {
      for (long n : {10000L, 100000L, 1000000L}) {
        if (n == 1000000L && !large && !(dim == 2 && p == 1)) continue;
        b->Args({dim, p, n});
      }
    }
  }
  b->ArgNames({"dim", "p", "n"})->Unit(benchmark::kMillisecond)->MinTime(0.2);
}

BENCHMARK(BM_StencilSearch)->Apply(sizes);
BENCHMARK(BM_ShapeCentroid)->Apply(sizes);
BENCHMARK(BM_ShapeGauss)->Apply(sizes);
BENCHMARK(BM_ApplyGradient)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
