// Time per steady SIMPLE outer iteration and cell-iterations per second, per reconstruction
// order p (1 = least squares, 2-3 = MLS, method.md §1.8), for the lid-driven cavity (Re = 100)
// 32^2 ... 256^2 and the 3D box 16^3, 32^3, 64^3 (uniform inlet at x = 0, outlet, walls).
// Each benchmark iteration is ONE outer iteration (solve_steady with max_steady_iterations = 1)
// after a few warm-up iterations that leave the start-up transient.
//
// Counters (all per outer iteration unless named otherwise):
//   cells                  number of cells
//   cell_iterations_per_s  cells x outer iterations / CPU second
//   p_its, u_its           pressure (CG+IC) and momentum (BiCGSTAB) linear-solver iterations,
//                          mean over the measured outer iterations (IterationReport)
//   first_cpu_ms           CPU time of the very first outer iteration: it builds the gradient
//                          and, for p >= 2, the MLS operators (FluidSolver::ensure_operators)
//   setup_cpu_ms           first_cpu_ms minus the mean CPU time of the measured iterations:
//                          an estimate of the one-off operator set-up (the first iteration's
//                          linear solves are not exactly those of a later one)
// Per-stage shares are measured with perf on this binary (docs/performance/fluid.md), not with
// timers in src/.
#include <benchmark/benchmark.h>
#include <time.h>

#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {
namespace {

// CPU time of the calling thread [s] (the machine is shared: wall time is not the cost).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void run(benchmark::State& state, const mesh::Mesh& m, BoundaryConditions bcs, int order,
         int warm_up) {
  FluidParams prm;
  prm.order = order;
  prm.viscosity = 0.01;
  prm.max_steady_iterations = 1;
  prm.outer_tolerance = 1e-30;
  FluidSolver s(m, prm, std::move(bcs));
  const double t0 = thread_cpu_seconds();
  s.solve_steady();  // builds the operators
  const double first = thread_cpu_seconds() - t0;
  for (int k = 1; k < warm_up; ++k) s.solve_steady();  // leave the start-up transient
  long iterations = 0;
  long p_its = 0;
  long u_its = 0;
  const double t1 = thread_cpu_seconds();
  for (auto _ : state) {
    const StepReport r = s.solve_steady();
    benchmark::DoNotOptimize(r.outer_iterations);
    p_its += r.last().pressure_iterations;
    u_its += r.last().momentum_iterations;
    ++iterations;
  }
  const double per_iteration = (thread_cpu_seconds() - t1) / static_cast<double>(iterations);
  const auto n = static_cast<double>(iterations);
  state.counters["cells"] = m.n_cells();
  state.counters["cell_iterations_per_s"] =
      benchmark::Counter(n * m.n_cells(), benchmark::Counter::kIsRate);
  state.counters["p_its"] = static_cast<double>(p_its) / n;
  state.counters["u_its"] = static_cast<double>(u_its) / n;
  state.counters["first_cpu_ms"] = 1e3 * first;
  state.counters["setup_cpu_ms"] = 1e3 * (first - per_iteration);
}

// Args: cells per side, order.
void BM_Cavity2D(benchmark::State& state) {
  const auto n = static_cast<Index>(state.range(0));
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, n, n, 1.0, false, std::nullopt});
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::no_slip_wall());
  bcs.set("outlet", PatchBc::no_slip_wall());
  bcs.set("top", PatchBc::moving_wall(Vec3(1, 0, 0)));
  run(state, m, std::move(bcs), static_cast<int>(state.range(1)), 5);
}
// 32^2 and 64^2 for the scaling fit; 256^2 at a fixed, small iteration count.
BENCHMARK(BM_Cavity2D)
    ->ArgsProduct({{32, 64, 128}, {1, 2, 3}})
    ->MinTime(1.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cavity2D)
    ->ArgsProduct({{256}, {1, 2, 3}})
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

// Args: cells per side, order. Uniform inlet at x = 0, outlet at x = 1, no-slip walls.
void BM_Box3D(benchmark::State& state) {
  const auto n = static_cast<Index>(state.range(0));
  const mesh::Mesh m =
      mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), n, n, n, false, std::nullopt});
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::uniform_inlet(Vec3(1, 0, 0)));
  run(state, m, std::move(bcs), static_cast<int>(state.range(1)), n > 32 ? 3 : 5);
}
BENCHMARK(BM_Box3D)
    ->ArgsProduct({{16, 32}, {1, 2, 3}})
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
// 64^3 = 262 144 cells: 3 warm-up and 3 measured outer iterations (seconds each). For p >= 2
// the MLS operators take about 12-15 GB at 64^3 (docs/performance/fluid.md).
BENCHMARK(BM_Box3D)->ArgsProduct({{64}, {1, 2, 3}})->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace frazil::fluid

BENCHMARK_MAIN();
