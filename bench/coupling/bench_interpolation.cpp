// Fluid velocity at particles (docs/performance/coupling.md, method.md §4.3): cost per
// particle of VelocityInterpolator::at for taylor (first-order, LSQ gradient), mls (degree
// 1-3, one MLS solve per particle over the cached host-cell stencil) and host_cell, and of
// the per-fluid-step update() and the set-up per cell. 1e4 particles at random points of
// random cells, sorted by host cell (the coupled step re-sorts particles by cell), on 2D
// quads/triangles (128 x 128) and 3D hexahedra (24^3) / tetrahedra (6 x 12^3).
// Throughput only, no pass/fail. Counters: ns_per_particle, ns_per_cell.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "coupling/interpolation.hpp"
#include "fluid/fields.hpp"
#include "mesh/mesh.hpp"

namespace {

using frazil::Index;
using frazil::Real;
using frazil::Vec3;
namespace coupling = frazil::coupling;
namespace mesh = frazil::mesh;

constexpr int kParticles = 10000;

const mesh::Mesh& get_mesh(int shape) {
  static std::unique_ptr<mesh::Mesh> meshes[4];
  if (!meshes[shape]) {
    if (shape < 2) {
      mesh::ChannelSpec s{1.0, 1.0, 128, 128};
      s.triangles = shape == 1;
      meshes[shape] = std::make_unique<mesh::Mesh>(mesh::make_channel_2d(s));
    } else {
      const Index n = shape == 2 ? 24 : 12;
      mesh::BoxSpec s{Vec3(0, 0, 0), Vec3(1, 1, 1), n, n, n};
      s.tetrahedra = shape == 3;
      meshes[shape] = std::make_unique<mesh::Mesh>(mesh::make_box_3d(s));
    }
  }
  return *meshes[shape];
}

const char* kShapeName[] = {"quads128", "triangles128", "hexes24", "tets12"};

frazil::fluid::VectorField field(const mesh::Mesh& m) {
  frazil::fluid::VectorField u(m.n_cells());
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    u.set(c, Vec3(std::sin(2 * x[0] + 1) * std::cos(1.5 * x[1]), std::cos(1.7 * x[0]) + x[2],
                  std::sin(x[0] + x[1] + x[2])));
  }
  return u;
}

struct Particles {
  std::vector<Vec3> x;
  std::vector<Index> host;
};

Particles particles(const mesh::Mesh& m) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<Index> cell(0, m.n_cells() - 1);
  std::uniform_real_distribution<Real> u(1e-12, 1.0);
  Particles p;
  p.host.resize(kParticles);
  for (Index& h : p.host) h = cell(rng);
  std::sort(p.host.begin(), p.host.end());
  for (Index h : p.host) {
    Vec3 x = Vec3::Zero();
    Real ws = 0;
    for (Index q : m.cell_points(h)) {
      const Real w = -std::log(u(rng));
      x += w * m.points()[q];
      ws += w;
    }
    p.x.push_back(x / ws);
  }
  return p;
}

// Kind argument: 0 taylor, 1..3 mls of that degree, 4 host_cell.
coupling::InterpolationKind kind_of(int k) {
  return k == 0   ? coupling::InterpolationKind::taylor
         : k == 4 ? coupling::InterpolationKind::host_cell
                  : coupling::InterpolationKind::mls;
}

coupling::MlsInterpolationOptions options_of(int k) {
  coupling::MlsInterpolationOptions o;
  if (k >= 1 && k <= 3) o.degree = k;
  return o;
}

const char* kKindName[] = {"taylor", "mls_p1", "mls_p2", "mls_p3", "host_cell"};

void label(benchmark::State& state) {
  state.SetLabel(std::string(kShapeName[state.range(0)]) + "/" + kKindName[state.range(1)]);
}

void BM_InterpolateAt(benchmark::State& state) {
  const mesh::Mesh& m = get_mesh(static_cast<int>(state.range(0)));
  const int k = static_cast<int>(state.range(1));
  coupling::VelocityInterpolator interp(m, kind_of(k), options_of(k));
  interp.update(field(m));
  const Particles p = particles(m);
  for (auto _ : state) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < p.x.size(); ++i) sum += interp.at(p.x[i], p.host[i]);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["ns_per_particle"] =
      benchmark::Counter(kParticles * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                benchmark::Counter::kInvert);
  label(state);
}

void BM_Update(benchmark::State& state) {
  const mesh::Mesh& m = get_mesh(static_cast<int>(state.range(0)));
  const int k = static_cast<int>(state.range(1));
  coupling::VelocityInterpolator interp(m, kind_of(k), options_of(k));
  const auto u = field(m);
  for (auto _ : state) interp.update(u);
  state.counters["ns_per_cell"] =
      benchmark::Counter(m.n_cells() * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
  label(state);
}

void BM_Setup(benchmark::State& state) {
  const mesh::Mesh& m = get_mesh(static_cast<int>(state.range(0)));
  const int k = static_cast<int>(state.range(1));
  for (auto _ : state) {
    coupling::VelocityInterpolator interp(m, kind_of(k), options_of(k));
    benchmark::DoNotOptimize(&interp);
  }
  state.counters["ns_per_cell"] =
      benchmark::Counter(m.n_cells() * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
  label(state);
}

void all_at(benchmark::internal::Benchmark* b) {
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < 5; ++k) b->Args({s, k});
}
void taylor_mls2(benchmark::internal::Benchmark* b) {
  for (int s = 0; s < 4; ++s)
    for (int k : {0, 2}) b->Args({s, k});
}

BENCHMARK(BM_InterpolateAt)->Apply(all_at)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Update)->Apply(taylor_mls2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Setup)->Apply(taylor_mls2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
