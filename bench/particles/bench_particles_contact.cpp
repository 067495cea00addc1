// Contact-solve time per step and iterations to tolerance (tol = 1e-3 r) for uzawa, apgd and
// pgs, cold (lambda = 0) and warm-started (lambda of the previous step), on dense packs:
// touching monodisperse hexagonal (2D) / FCC (3D) packs of r = 200 um resting on a floor
// between walls, approaching at 1 cm/s under gravity, dt = 1 ms (the set-up of method.md §3.7).
// The pack is stepped 20 times first (the approach is stopped at the first contact step), so
// that the warm start is the previous step's value in a quasi-static bed.
// Args: {dim, n_target, solver (0 uzawa, 1 apgd, 2 pgs), warm (0/1)}.
#include <benchmark/benchmark.h>

#include <cmath>

#include "particles/analytic_fluid.hpp"
#include "particles/contact/solver.hpp"
#include "particles/particle_system.hpp"

namespace fp = frazil::particles;
namespace fc = frazil::particles::contact;
using frazil::Index;
using frazil::Real;
using frazil::Vec3;

namespace {
constexpr Real kR = 200e-6;

fp::Plane plane(Vec3 p, Vec3 n) {
  fp::Plane pl;
  pl.point = p;
  pl.normal = n;
  return pl;
}

// Wide, shallow packs (depth ~ sqrt(N/2.5) rows in 2D, ~ N^(1/3) layers in 3D).
void build_pack(fp::ParticleSystem& sys, int dim, int n_target) {
  const Vec3 v0(0, -0.01, 0);
  if (dim == 2) {
    const int rows = static_cast<int>(std::round(std::sqrt(n_target / 2.5)));
    const int cols = (n_target + rows - 1) / rows;
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < cols; ++i)
        sys.store().add_with_density(
            Vec3(kR + (2 * i + (j % 2)) * kR, kR + j * std::sqrt(3.0) * kR, 0), v0, kR, 917);
    sys.planes() = {plane(Vec3::Zero(), Vec3::UnitY()), plane(Vec3::Zero(), Vec3::UnitX()),
                    plane(Vec3((2 * cols + 1) * kR, 0, 0), -Vec3::UnitX())};
    return;
  }
  // FCC, cubic cell a = 2 sqrt(2) r, 4 sites per cell; y vertical.
  const Real a = 2 * std::sqrt(2.0) * kR;
  const int m = static_cast<int>(std::ceil(std::cbrt(n_target / 4.0)));
  const Vec3 basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
  Real hi_x = 0, hi_z = 0;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        for (const Vec3& b : basis) {
          const Vec3 x = a * (Vec3(i, j, k) + b) + Vec3(kR, kR, kR);
          sys.store().add_with_density(x, v0, kR, 917);
          hi_x = std::max(hi_x, x.x() + kR);
          hi_z = std::max(hi_z, x.z() + kR);
        }
  sys.planes() = {plane(Vec3::Zero(), Vec3::UnitY()), plane(Vec3::Zero(), Vec3::UnitX()),
                  plane(Vec3(hi_x, 0, 0), -Vec3::UnitX()), plane(Vec3::Zero(), Vec3::UnitZ()),
                  plane(Vec3(0, 0, hi_z), -Vec3::UnitZ())};
}

void BM_ContactSolve(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const int n_target = static_cast<int>(state.range(1));
  const auto kind = static_cast<fc::SolverKind>(state.range(2));
  const bool warm = state.range(3) != 0;
  fp::ParticleSystemConfig cfg;
  cfg.dim = dim;
  cfg.drag = fp::DragLaw::none;
  cfg.solver = fc::SolverKind::apgd;  // preparation steps
  fp::ParticleSystem sys(cfg);
  build_pack(sys, dim, n_target);
  fp::AnalyticFluidParams fpar;
  fpar.density = 0;
  fpar.viscosity = 0;
  const fp::AnalyticFluid fluid(fpar);
  const Real dt = 1e-3;
  for (int k = 0; k < 20; ++k) sys.step(fluid, dt);
  const fc::MultiplierCache previous = sys.multiplier_cache();
  sys.solve_velocities(fluid, dt);  // assembles the problem of step 21
  const fc::ContactProblem& pb = sys.contact_problem();
  std::vector<Real> lambda0(static_cast<std::size_t>(pb.n_rows()), 0.0), lambda,
      phi(lambda0.size());
  if (warm) previous.lookup(pb.rows.key, lambda0);
  std::vector<Vec3> v(static_cast<std::size_t>(pb.n_particles()));
  fc::SolverOptions opt;
  opt.kind = kind;
  opt.tolerance = 1e-3 * kR;
  fc::SolverResult res;
  for (auto _ : state) {
    lambda = lambda0;
    res = fc::solve(pb, opt, lambda, v, phi);
    benchmark::DoNotOptimize(lambda.data());
  }
  state.counters["particles"] = static_cast<double>(sys.store().size());
  state.counters["rows"] = static_cast<double>(pb.n_rows());
  state.counters["iterations"] = res.iterations;
  state.counters["products"] = res.products;
  state.counters["converged"] = res.converged ? 1 : 0;
  state.counters["residual_over_tol"] = res.residual() / opt.tolerance;
  state.SetLabel(std::string(fc::solver_name(kind)) + (warm ? " warm" : " cold"));
}

void args(benchmark::internal::Benchmark* b) {
  for (int dim : {2, 3})
    for (int n : {1000, 10000, 100000})
      for (int s : {0, 1, 2})
        for (int w : {0, 1}) b->Args({dim, n, s, w});
}
}  // namespace

BENCHMARK(BM_ContactSolve)->Apply(args)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
