// Mesh benchmarks: build + geometry of generated meshes (10^4 - 10^6 cells, 2D and 3D), the
// from_csr stage alone (geometry, classification, checks, quality), and point location per
// second (kd-tree path vs walk from a nearby hint). Throughput only; never pass/fail.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"

namespace frazil::mesh {
namespace {

Mesh channel(Index target, bool tri) {
  const Index n = static_cast<Index>(std::lround(std::sqrt(target / (tri ? 2.0 : 1.0))));
  return make_channel_2d({1.0, 1.0, n, n, 1.0, tri});
}
Mesh box(Index target, bool tet) {
  const Index n = static_cast<Index>(std::lround(std::cbrt(target / (tet ? 6.0 : 1.0))));
  return make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), n, n, n, tet});
}

template <bool Tri>
void BM_BuildChannel2D(benchmark::State& state) {
  Index cells = 0;
  for (auto _ : state) {
    Mesh m = channel(static_cast<Index>(state.range(0)), Tri);
    cells = m.n_cells();
    benchmark::DoNotOptimize(m.total_volume());
  }
  state.counters["cells"] = cells;
  state.counters["cells/s"] =
      benchmark::Counter(cells, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BuildChannel2D<false>)
    ->Name("build/channel2d_quads")
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildChannel2D<true>)
    ->Name("build/channel2d_triangles")
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Unit(benchmark::kMillisecond);

template <bool Tet>
void BM_BuildBox3D(benchmark::State& state) {
  Index cells = 0;
  for (auto _ : state) {
    Mesh m = box(static_cast<Index>(state.range(0)), Tet);
    cells = m.n_cells();
    benchmark::DoNotOptimize(m.total_volume());
  }
  state.counters["cells"] = cells;
  state.counters["cells/s"] =
      benchmark::Counter(cells, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BuildBox3D<false>)
    ->Name("build/box3d_hexes")
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildBox3D<true>)
    ->Name("build/box3d_tets")
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Unit(benchmark::kMillisecond);

// from_csr alone: topology checks, cell CSR, geometry, classification, checks, quality.
template <int Dim>
void BM_FromCsr(benchmark::State& state) {
  const Mesh src = Dim == 2 ? channel(static_cast<Index>(state.range(0)), false)
                            : box(static_cast<Index>(state.range(0)), false);
  std::vector<Index> offset{0}, fp, owner, neighbour;
  for (Index f = 0; f < src.n_faces(); ++f) {
    for (Index p : src.face_points(f)) fp.push_back(p);
    offset.push_back(static_cast<Index>(fp.size()));
    owner.push_back(src.owner(f));
    if (f < src.n_internal_faces()) neighbour.push_back(src.neighbour(f));
  }
  for (auto _ : state) {
    Mesh m = Mesh::from_csr(Dim, src.points(), offset, fp, owner, neighbour, src.patches(),
                            src.face_zones());
    benchmark::DoNotOptimize(m.total_volume());
  }
  state.counters["cells"] = src.n_cells();
  state.counters["cells/s"] =
      benchmark::Counter(src.n_cells(), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FromCsr<2>)
    ->Name("from_csr/2d_quads")
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FromCsr<3>)
    ->Name("from_csr/3d_hexes")
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Unit(benchmark::kMillisecond);

// Point location on a ~1e5-cell mesh: mode 0 = locate (kd-tree guess + walk), 1 = exact test
// on kd-tree neighbours only, 2 = walk from the cell of a point 0.3 h away (particle step).
template <int Dim, bool Unstructured>
void BM_Locate(benchmark::State& state) {
  const Mesh m = Dim == 2 ? channel(100000, Unstructured) : box(100000, Unstructured);
  const PointLocator loc(m);
  const int mode = static_cast<int>(state.range(0));
  const Real h = std::pow(m.total_volume() / m.n_cells(), 1.0 / Dim);
  std::mt19937 rng(1);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  const std::size_t n = 1 << 14;
  std::vector<Vec3> x(n), y(n);
  std::vector<Index> hint(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) {
      x[i][d] = 0.01 + 0.98 * u(rng);
      y[i][d] = x[i][d] + 0.3 * h * (2 * u(rng) - 1);
    }
    if (Dim == 2) x[i].z() = y[i].z() = 0;
    hint[i] = loc.locate(x[i]);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    Index c;
    if (mode == 0) {
      c = loc.locate(y[i]);
    } else if (mode == 1) {
      c = loc.locate_by_tree(y[i]);
    } else {
      c = loc.locate_from(y[i], hint[i]);
    }
    benchmark::DoNotOptimize(c);
    i = (i + 1) & (n - 1);
  }
  state.counters["cells"] = m.n_cells();
  state.counters["points/s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Locate<2, false>)->Name("locate/2d_quads")->ArgName("mode")->DenseRange(0, 2);
BENCHMARK(BM_Locate<2, true>)->Name("locate/2d_triangles")->ArgName("mode")->DenseRange(0, 2);
BENCHMARK(BM_Locate<3, false>)->Name("locate/3d_hexes")->ArgName("mode")->DenseRange(0, 2);
BENCHMARK(BM_Locate<3, true>)->Name("locate/3d_tets")->ArgName("mode")->DenseRange(0, 2);

}  // namespace
}  // namespace frazil::mesh

BENCHMARK_MAIN();
