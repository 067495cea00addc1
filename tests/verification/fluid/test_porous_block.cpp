// Uniform porous block in a channel (references.md §9, method.md §4.5): plug flow (symmetry
// walls), block of length Lb with 1/K (and Forchheimer beta): Darcy dp = mu U Lb / K, Ergun /
// Forchheimer dp = (mu U / K + beta U^2) Lb, to 1 %.
#include <gtest/gtest.h>

#include <cstdio>

#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {
namespace {

double porous_dp(double beta) {
  const double L = 1.0, U = 0.01, mu = 1e-3, rho = 1000.0, K = 1e-4;
  const mesh::Mesh m = mesh::make_channel_2d({L, 0.1, 50, 2, 1.0, false, std::nullopt});
  FluidParams prm;
  prm.density = rho;
  prm.viscosity = mu;
  prm.outer_tolerance = 1e-10;
  prm.pressure_solver.rel_tolerance = 1e-8;
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::uniform_inlet(Vec3(U, 0, 0)));
  bcs.set("bottom", PatchBc::symmetry());
  bcs.set("top", PatchBc::symmetry());
  FluidSolver s(m, prm, bcs);
  std::vector<double> inv_k(static_cast<std::size_t>(m.n_cells()), 0.0), b(inv_k);
  for (Index c = 0; c < m.n_cells(); ++c) {
    const double x = m.cell_centroid(c).x();
    if (x > 0.4 && x < 0.6) {
      inv_k[c] = 1.0 / K;
      b[c] = beta;
    }
  }
  s.set_porous_sink(inv_k, b);
  const StepReport r = s.solve_steady();
  EXPECT_TRUE(r.converged);
  return s.pressure_drop("inlet", "outlet");
}

TEST(PorousBlock, DarcyLaw) {
  const double expected = 1e-3 * 0.01 * 0.2 / 1e-4;
  const double dp = porous_dp(0.0);
  std::printf("darcy dp = %.6g (expected %.6g)\n", dp, expected);
  EXPECT_NEAR(dp, expected, 0.01 * expected);
}

TEST(PorousBlock, ForchheimerQuadraticLaw) {
  const double beta = 1000.0;  // beta U^2 = mu U / K: both parts equal
  const double expected = (1e-3 * 0.01 / 1e-4 + beta * 0.01 * 0.01) * 0.2;
  const double dp = porous_dp(beta);
  std::printf("ergun dp = %.6g (expected %.6g)\n", dp, expected);
  EXPECT_NEAR(dp, expected, 0.01 * expected);
}

}  // namespace
}  // namespace frazil::fluid
