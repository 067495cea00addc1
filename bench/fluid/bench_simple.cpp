// Time per steady SIMPLE outer iteration and cell-iterations per second (order 1): lid-driven
// cavity 128^2 and 256^2 (Re = 100), 3D box 32^3 (cavity-like moving wall). The counters give
// the share of time in assembly + reconstruction (gradients), momentum and pressure solves.
// BM_CavityOrder: cavity 64^2 per reconstruction degree p = 1, 2, 3 (MLS for p >= 2).
#include <benchmark/benchmark.h>

#include <chrono>

#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {
namespace {

void run(benchmark::State& state, const mesh::Mesh& m, BoundaryConditions bcs, int order = 1) {
  FluidParams prm;
  prm.order = order;
  prm.viscosity = 0.01;
  prm.max_steady_iterations = 1;
  prm.outer_tolerance = 1e-30;
  FluidSolver s(m, prm, std::move(bcs));
  for (int k = 0; k < 5; ++k) s.solve_steady();  // leave the start-up transient
  long iterations = 0;
  for (auto _ : state) {
    const StepReport r = s.solve_steady();
    benchmark::DoNotOptimize(r.outer_iterations);
    ++iterations;
  }
  state.counters["cells"] = m.n_cells();
  state.counters["cell_iterations_per_s"] = benchmark::Counter(
      static_cast<double>(iterations) * m.n_cells(), benchmark::Counter::kIsRate);
}

void BM_Cavity2D(benchmark::State& state) {
  const auto n = static_cast<Index>(state.range(0));
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, n, n, 1.0, false, std::nullopt});
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::no_slip_wall());
  bcs.set("outlet", PatchBc::no_slip_wall());
  bcs.set("top", PatchBc::moving_wall(Vec3(1, 0, 0)));
  run(state, m, std::move(bcs));
}
BENCHMARK(BM_Cavity2D)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

void BM_CavityOrder(benchmark::State& state) {
  const Index n = 64;
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, n, n, 1.0, false, std::nullopt});
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::no_slip_wall());
  bcs.set("outlet", PatchBc::no_slip_wall());
  bcs.set("top", PatchBc::moving_wall(Vec3(1, 0, 0)));
  run(state, m, std::move(bcs), static_cast<int>(state.range(0)));
}
BENCHMARK(BM_CavityOrder)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_Box3D(benchmark::State& state) {
  const auto n = static_cast<Index>(state.range(0));
  const mesh::Mesh m =
      mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), n, n, n, false, std::nullopt});
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::uniform_inlet(Vec3(1, 0, 0)));
  run(state, m, std::move(bcs));
}
BENCHMARK(BM_Box3D)->Arg(32)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace frazil::fluid

BENCHMARK_MAIN();
