// Uniform porous block in a channel (references.md §9, method.md §4.5): plug flow (symmetry
// walls), block of length Lb with 1/K (and Forchheimer beta): Darcy dp = mu U Lb / K, Ergun /
// Forchheimer dp = (mu U / K + beta U^2) Lb, to 1 %.
// Layered block (a porous jump inside the flow, as at a deposit front): the lower half of the
// block nearly impermeable (K_shut / K_open = 1e-6), the upper half permeable. In the Darcy limit
// all the flow passes the open layer, dp = mu (2U) Lb / K_open, and the pressure is the same
// linear function of x in both layers (no cross-flow away from the ends). Neglected: Brinkman
// layers (K_open / h^2 = 4e-4), the entrance contraction (rho U^2 = 1e-5 dp), the shut layer's
// flow (1e-6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fluid/fluid_solver.hpp"
#include "porous_channel.hpp"

namespace frazil::fluid {
namespace {

double porous_dp(double beta) {
  const double L = 1.0, U = 0.01, mu = 1e-3, rho = 1000.0, K = 1e-4;
  const mesh::Mesh m = mesh::make_channel_2d({L, 0.1, 50, 2, 1.0, false, std::nullopt});
  FluidSolver s(m, tight_params(rho, mu, 1e-10, 1e-8), plug_flow_bcs(m, U));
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

struct LayeredBlock {
  double dp, dp_darcy, worst_open, worst_shut;  // worst |p - p_Darcy| / dp_darcy per layer
  bool converged;
};

// nx x 10 cells on a 1 x 0.1 channel, slip walls, viscous flow (Re = rho U H / mu = 0.1).
LayeredBlock layered_block(Index nx) {
  const double L = 1.0, H = 0.1, U = 0.01, mu = 1.0, rho = 100.0;
  const double x0 = 0.4, lb = 0.2, k_open = 1e-6, k_shut = 1e-12;
  const mesh::Mesh m = mesh::make_channel_2d({L, H, nx, 10, 1.0, false, std::nullopt});
  FluidSolver s(m, tight_params(rho, mu, 1e-9, 1e-10), plug_flow_bcs(m, U));
  std::vector<double> inv_k(static_cast<std::size_t>(m.n_cells()), 0.0), beta(inv_k);
  auto in_block = [&](const Vec3& x) { return x.x() > x0 && x.x() < x0 + lb; };
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    if (in_block(x)) inv_k[c] = x.y() < H / 2 ? 1.0 / k_shut : 1.0 / k_open;
  }
  s.set_porous_sink(inv_k, beta);
  LayeredBlock out{};
  out.converged = s.solve_steady().converged;
  out.dp = s.pressure_drop("inlet", "outlet");
  out.dp_darcy = mu * 2.0 * U * lb / k_open;
  // The Darcy line through the open layer's mean pressure at the block's mid-length (the two
  // cell columns next to it).
  const double dx = L / static_cast<double>(nx);
  double p_mid = 0.0, n_mid = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    if (std::abs(x.x() - (x0 + lb / 2)) < dx && x.y() > H / 2) {
      p_mid += s.pressure()[c];
      n_mid += 1.0;
    }
  }
  p_mid /= n_mid;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    if (!in_block(x)) continue;
    const double line = p_mid - out.dp_darcy * (x.x() - (x0 + lb / 2)) / lb;
    const double e = std::abs(s.pressure()[c] - line) / out.dp_darcy;
    double& worst = x.y() < H / 2 ? out.worst_shut : out.worst_open;
    worst = std::max(worst, e);
  }
  std::printf(
      "layered block %dx10: dp %.6g (Darcy %.6g), worst |p - p_Darcy|/dp open %.3g, "
      "shut %.3g\n",
      nx, out.dp, out.dp_darcy, out.worst_open, out.worst_shut);
  return out;
}

// With the geometric interpolation of the Rhie–Chow predictor this case diverged (NaN after
// ~2900 steady iterations): across the sink jump the clear side's velocity pushed a flux into the
// shut cells that only pressure jumps of order (sink / a~) could cancel, and those jumps entered
// the clear cells' least-squares pressure gradients. The predictor now weights its interpolation
// by the porous part of a~ (rhie_chow.hpp; docs/validation/coupling.md §7.1).
TEST(PorousBlock, LayeredBlockPressureFollowsDarcyInBothLayers) {
  const LayeredBlock coarse = layered_block(100);
  const LayeredBlock fine = layered_block(200);
  EXPECT_TRUE(coarse.converged);
  EXPECT_TRUE(fine.converged);
  for (const LayeredBlock* b : {&coarse, &fine}) {
    EXPECT_LE(b->worst_open, 0.01);
    EXPECT_LE(b->worst_shut, 0.01);
  }
  // dp error. With the plain least-squares pressure gradient the block ends cost an O(dx^2)
  // error (-2.49 % on 100 x 10, -0.91 % on 200 x 10): the clear cells next to the block took the
  // block's steep pressure drop into their gradients. The sink-consistent gradient
  // (sink_consistent_gradient.hpp) removes it; what is left is the shear of the open layer on the
  // shut one through the two-point viscous flux across their interface, mu u_open / h_y per unit
  // length against the Darcy resistance mu u_open H_open / K_open, i.e. dp / dp_Darcy - 1 =
  // K_open / (h_y H_open) = 0.2 % (h_y = 0.01 on both meshes, so it does not shrink with dx).
  // Gate: 2x that estimate (block ends included) on both meshes.
  const double shear = 1e-6 / (0.01 * 0.05);
  for (const LayeredBlock* b : {&coarse, &fine}) {
    EXPECT_LE(std::abs(b->dp / b->dp_darcy - 1.0), 2.0 * shear);
  }
}

}  // namespace
}  // namespace frazil::fluid
