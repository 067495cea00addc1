// Particle-steps per second for a whole pour step (fluid sampling, forces, exponential
// integrator, neighbour search, assembly, warm-started APGD, move): N particles of radii
// 150-250 um on a loose lattice falling into a box in quiescent fuel (SN drag), dt = 2 ms.
// Args: {dim, N}. The first 100 steps are untimed (the pour starts), then 50 timed steps.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "particles/analytic_fluid.hpp"
#include "particles/particle_system.hpp"

namespace fp = frazil::particles;
using frazil::Real;
using frazil::Vec3;

namespace {
void BM_PourStep(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  fp::ParticleSystemConfig cfg;
  cfg.dim = dim;
  fp::ParticleSystem sys(cfg);
  const Real s = 520e-6;
  const int per_row = dim == 2 ? static_cast<int>(std::round(std::sqrt(n * 2.0)))
                               : static_cast<int>(std::round(std::cbrt(n * 2.0)));
  const Real width = per_row * s;
  auto plane = [](Vec3 p, Vec3 nn) {
    fp::Plane pl;
    pl.point = p;
    pl.normal = nn;
    return pl;
  };
  sys.planes() = {plane(Vec3::Zero(), Vec3::UnitY()), plane(Vec3::Zero(), Vec3::UnitX()),
                  plane(Vec3(width, 0, 0), -Vec3::UnitX())};
  if (dim == 3) {
    sys.planes().push_back(plane(Vec3::Zero(), Vec3::UnitZ()));
    sys.planes().push_back(plane(Vec3(0, 0, width), -Vec3::UnitZ()));
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<Real> rad(150e-6, 250e-6), jit(-0.5, 0.5);
  const int per_layer = dim == 3 ? per_row * per_row : per_row;
  for (int k = 0; k < n; ++k) {
    const int layer = k / per_layer, in = k % per_layer;
    sys.store().add_with_density(Vec3((in % per_row + 0.5) * s, (layer + 0.5) * s,
                                      dim == 3 ? (in / per_row + 0.5) * s : 0.0),
                                 Vec3(0.01 * jit(rng), 0, dim == 3 ? 0.01 * jit(rng) : 0.0),
                                 rad(rng), 917);
  }
  fp::AnalyticFluidParams fpar;
  const fp::AnalyticFluid fluid(fpar);
  for (int k = 0; k < 100; ++k) sys.step(fluid, 2e-3);
  long iters = 0, steps = 0;
  for (auto _ : state) {
    for (int k = 0; k < 50; ++k) {
      iters += sys.step(fluid, 2e-3).iterations;
      ++steps;
    }
  }
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n) * steps, benchmark::Counter::kIsRate);
  state.counters["mean_iterations"] = static_cast<double>(iters) / static_cast<double>(steps);
}
}  // namespace

BENCHMARK(BM_PourStep)
    ->Args({2, 1000})
    ->Args({2, 10000})
    ->Args({3, 1000})
    ->Args({3, 10000})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
