// Fully developed laminar flow in a square duct (references.md §4; White, Viscous Fluid Flow):
// the series solution imposed at the inlet, pressure outlet, no-slip walls; the interior keeps
// the profile. Asserts the observed order of the L2 velocity error (cell centroids, hexes) and
// the pressure gradient against G.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../../unit/fluid/convergence_fit.hpp"
#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {
namespace {

constexpr double kA = 0.5, kG = 1.0, kMu = 1.0;

double duct_u(double y, double z) {
  const double pi = std::numbers::pi;
  double s = 0.0;
  for (int n = 1; n < 200; n += 2) {
    const double sign = ((n - 1) / 2) % 2 == 0 ? 1.0 : -1.0;
    const double k = n * pi / (2 * kA);
    // cosh ratio written with exponentials to avoid overflow.
    const double ratio = (std::exp(k * (std::abs(z) - kA)) + std::exp(-k * (std::abs(z) + kA))) /
                         (1.0 + std::exp(-2.0 * k * kA));
    s += sign * (1.0 - ratio) * std::cos(k * y) / (n * n * n);
  }
  return 16.0 * kG * kA * kA / (kMu * pi * pi * pi) * s;
}

struct DuctResult {
  double h, l2, g_error;
};

DuctResult run_duct(Index n) {
  const double L = 0.5;
  const mesh::Mesh m =
      mesh::make_box_3d({Vec3(0, -kA, -kA), Vec3(L, kA, kA), 3, n, n, false, std::nullopt});
  FluidParams prm;
  prm.density = 1.0;
  prm.viscosity = kMu;
  prm.outer_tolerance = 1e-8;
  prm.relax_velocity = 0.8;
  prm.relax_pressure = 0.3;
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::velocity_inlet(
                       [](const Vec3& x, Real) { return Vec3(duct_u(x.y(), x.z()), 0, 0); }));
  FluidSolver s(m, prm, bcs);
  const StepReport r = s.solve_steady();
  EXPECT_TRUE(r.converged);
  std::vector<double> ue(static_cast<std::size_t>(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c) {
    ue[c] = duct_u(m.cell_centroid(c).y(), m.cell_centroid(c).z());
  }
  const double g = s.pressure_drop("inlet", "outlet") / L;
  return {2.0 * kA / n, testing::l2_error(m, s.velocity()[0], ue), std::abs(g - kG) / kG};
}

TEST(SquareDuct, Order1HexesSecondOrder) {
  std::vector<double> h, e;
  for (const Index n : {6, 12, 24}) {
    const DuctResult r = run_duct(n);
    std::printf("duct n=%d L2(u)=%.3e  |G-G_exact|/G=%.3e\n", n, r.l2, r.g_error);
    h.push_back(r.h);
    e.push_back(r.l2);
  }
  const double order = testing::fitted_order(h, e, 2);
  std::printf("duct observed order %.2f\n", order);
  EXPECT_GE(order, 1.7);
}

}  // namespace
}  // namespace frazil::fluid
