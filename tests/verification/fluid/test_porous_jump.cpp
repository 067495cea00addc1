// Porous jump face zone (src/fluid/porous_jump.hpp): a thin medium of
// permeability K, thickness t and inertial resistance C2 across a channel at mid-length, with
// the jump p_up - p_down = (mu t/K) U + 1/2 C2 rho t U^2 (Fluent's porous-jump law).
//
// (a) Plug flow (symmetry walls, uniform inlet U, p = 0 at the outlet). Exact: u = (U, 0)
//     everywhere, p = J upstream and p = 0 downstream (no viscous loss in plug flow), so the
//     inlet-to-outlet drop is J and both sides are flat; gates: dp to 1 %,
//     cell pressures within 0.1 % of J of their side's constant, velocity within 0.1 % of U.
//     On quads and on split triangles (with the automatic non-orthogonal corrector), Darcy only
//     and with the inertial part.
// (b) Poiseuille channel (no-slip walls, parabolic inlet, Re = rho U H / mu = 0.01: Stokes flow)
//     with a Darcy medium of R = mu t/K. The jump integrated over the section is R Q (exact for
//     any profile: int u_n dy = Q). Lorentz's reciprocal theorem against plain Poiseuille flow
//     (u0, p0) gives the exact excess pressure drop  p_in - p0_in = R int u u0 dy / Q  (u the
//     velocity at the zone), which the medium flattens to the plug U up to wall layers of
//     thickness mu/R; the excess is R U + O(mu U/H) (measured: 10-16 mu U/H on 12-24 cells per
//     H, independent of R). With R H/mu = 1e4 that is <= 0.2 % and the gate is
//     dp = 12 mu U L/H^2 + R U to 1 %. (The discrete inflow is the midpoint rule of the
//     parabola, Q = U H (1 + h^2/(2 H^2)): 0.35 % more flow through the medium at h = H/12, an
//     O(h^2) error of the inlet condition, not of the zone.) The parabola
//     (u = 6 U y (H - y)/H^2) holds away from the
//     zone: the Stokes disturbance of a channel decays like exp(-4.21 |x - x0|/H)
//     (Papkovich-Fadle eigenvalue), below 2e-3 U at |x - x0| >= 1.5 H; gate 1 % of u_max there,
//     and the far-field pressure gradient 12 mu U/H^2 to 1 %.
// (c) Bad input throws frazil::InputError.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/fv_geometry.hpp"
#include "porous_channel.hpp"

namespace frazil::fluid {
namespace {

struct PlugResult {
  double dp, dp_zone, worst_p_up, worst_p_down, worst_u, worst_v;
  bool converged;
  int iterations;
};

PlugResult plug_flow(bool triangles, double c2, double preload = 0.0, double preload_speed = 0.0) {
  const double L = 1.0, H = 0.2, U = 0.01, mu = 1e-3, rho = 1000.0;
  const double K = 1e-8, t = 1e-3;
  const mesh::Mesh m = mesh::make_channel_2d({L, H, 40, 8, 1.0, triangles, 0.5});
  const FluidParams prm = tight_params(rho, mu, 1e-10, 1e-10);
  // Split triangles (26.6 deg) get the automatic non-orthogonal corrector, whose T_f term takes
  // the p' gradient with the zone's p' jump (without the jump, the Darcy case diverged).
  EXPECT_EQ(effective_non_orthogonal_correctors(prm, build_fv_geometry(m).max_non_orthogonality),
            triangles ? 1 : 0);
  FluidSolver s(m, prm, plug_flow_bcs(m, U));
  s.set_porous_jump(m.find_zone("filter")->faces, {K, t, c2, preload, preload_speed});
  const StepReport r = s.solve_steady();
  const double J =
      mu * t / K * U + 0.5 * c2 * rho * t * U * U + preload * U / std::hypot(U, preload_speed);
  PlugResult out{};
  out.converged = r.converged;
  out.iterations = r.outer_iterations;
  out.dp = s.pressure_drop("inlet", "outlet");
  out.dp_zone = s.pressure_drop_across_zone("filter");
  for (Index c = 0; c < m.n_cells(); ++c) {
    const bool up = m.cell_centroid(c).x() < 0.5;
    const double e = std::abs(s.pressure()[c] - (up ? J : 0.0)) / J;
    double& worst = up ? out.worst_p_up : out.worst_p_down;
    worst = std::max(worst, e);
    out.worst_u = std::max(out.worst_u, std::abs(s.velocity()[0][c] - U) / U);
    out.worst_v = std::max(out.worst_v, std::abs(s.velocity()[1][c]) / U);
  }
  std::printf(
      "plug %s C2=%g: dp %.6g (exact %.6g), zone jump %.6g, max|p-p_exact|/J up %.2e down "
      "%.2e, max|u-U|/U %.2e, max|v|/U %.2e (%d it)\n",
      triangles ? "triangles" : "quads", c2, out.dp, J, out.dp_zone, out.worst_p_up,
      out.worst_p_down, out.worst_u, out.worst_v, out.iterations);
  return out;
}

void expect_plug(const PlugResult& r, double J) {
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.dp, J, 0.01 * J);
  EXPECT_NEAR(r.dp_zone, J, 0.01 * J);
  EXPECT_LE(r.worst_p_up, 1e-3);  // flat: no spurious gradient next to the zone
  EXPECT_LE(r.worst_p_down, 1e-3);
  EXPECT_LE(r.worst_u, 1e-3);
  EXPECT_LE(r.worst_v, 1e-3);
}

constexpr double kDarcyJump = 1e-3 * 1e-3 / 1e-8 * 0.01;  // mu t U / K = 1 Pa
constexpr double kC2 = 2e4;  // 1/2 C2 rho t U^2 = 1 Pa: both parts equal

// A relief valve's preload (PorousJumpParams::preload): J = J_0 U / sqrt(U^2 + u_s^2) + R U, here
// J_0 = 3 Pa smoothed over u_s = U / 10 (its share 3 / sqrt(1.01) = 2.985 Pa) on the 1 Pa Darcy
// jump.
TEST(PorousJump, PlugFlowPreloadedJumpQuads) {
  expect_plug(plug_flow(false, 0.0, 3.0, 1e-3), kDarcyJump + 3.0 / std::sqrt(1.01));
}

TEST(PorousJump, PlugFlowPreloadedJumpTriangles) {
  expect_plug(plug_flow(true, 0.0, 3.0, 1e-3), kDarcyJump + 3.0 / std::sqrt(1.01));
}

TEST(PorousJump, PlugFlowDarcyJumpQuads) {
  expect_plug(plug_flow(false, 0.0), kDarcyJump);
}

TEST(PorousJump, PlugFlowDarcyJumpTriangles) {
  expect_plug(plug_flow(true, 0.0), kDarcyJump);
}

TEST(PorousJump, PlugFlowInertialJumpQuads) {
  expect_plug(plug_flow(false, kC2), 2.0 * kDarcyJump);
}

TEST(PorousJump, PlugFlowInertialJumpTriangles) {
  expect_plug(plug_flow(true, kC2), 2.0 * kDarcyJump);
}

// Transient algorithms (the jump state relaxed with alpha_p = 1 in PISO, the time terms in
// D_f): plug flow from rest, 20 steps of CFL 0.4; incompressible plug flow is steady from the
// first step, so the exact solution is the steady one at every step.
TEST(PorousJump, TransientPisoAndSimpleReachTheJump) {
  const double U = 0.01, mu = 1e-3, rho = 1000.0, K = 1e-8, t = 1e-3;
  const double J = mu * t / K * U + 0.5 * kC2 * rho * t * U * U;
  for (const char* algorithm : {"piso", "simple"}) {
    const mesh::Mesh m = mesh::make_channel_2d({1.0, 0.2, 40, 8, 1.0, true, 0.5});
    FluidParams prm = tight_params(rho, mu, 1e-9, 1e-10);
    prm.algorithm = algorithm;
    prm.piso_correctors = 3;
    prm.relax_velocity = 0.9;
    prm.max_outer_iterations = 50;
    FluidSolver s(m, prm, plug_flow_bcs(m, U));
    s.set_porous_jump(m.find_zone("filter")->faces, {K, t, kC2});
    for (int n = 0; n < 20; ++n) s.step(1.0);
    double worst_p = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      const double pe = m.cell_centroid(c).x() < 0.5 ? J : 0.0;
      worst_p = std::max(worst_p, std::abs(s.pressure()[c] - pe) / J);
    }
    const double dp = s.pressure_drop("inlet", "outlet");
    std::printf("transient %s: dp %.6g (exact %.6g), max|p - p_exact|/J %.2e\n", algorithm, dp, J,
                worst_p);
    EXPECT_NEAR(dp, J, 0.01 * J) << algorithm;
    EXPECT_LE(worst_p, 1e-3) << algorithm;
  }
}

TEST(PorousJump, PoiseuilleChannelDropIsPoiseuillePlusJump) {
  const double L = 6.0, H = 1.0, U = 0.01, mu = 1.0, rho = 1.0, x0 = 3.0;
  const double R = 1e4 * mu / H;  // R H / mu = 1e4
  const double t = 1e-2, K = mu * t / R;
  const mesh::Mesh m = mesh::make_channel_2d({L, H, 60, 12, 1.0, false, x0});
  FluidParams prm = tight_params(rho, mu, 1e-10, 1e-10);
  prm.relax_velocity = 0.8;
  prm.relax_pressure = 0.3;
  BoundaryConditions bcs(m);
  bcs.set("inlet", parabolic_inlet(m, "inlet", U));
  FluidSolver s(m, prm, bcs);
  s.set_porous_jump(m.find_zone("filter")->faces, {K, t, 0.0});
  const StepReport r = s.solve_steady();
  EXPECT_TRUE(r.converged);
  const double g = 12.0 * mu * U / (H * H);
  const double expected = g * L + R * U;
  const double dp = s.pressure_drop("inlet", "outlet");
  // Far field: parabola, and the pressure gradient from the centre-row cells (least squares
  // slope of p against x on each side, |x - x0| >= 1.5 H).
  double worst_u = 0.0, worst_v = 0.0;
  double sx[2] = {0, 0}, sp[2] = {0, 0}, sxx[2] = {0, 0}, sxp[2] = {0, 0}, n[2] = {0, 0};
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    if (std::abs(x.x() - x0) < 1.5 * H) continue;
    const double ue = 6.0 * U * x.y() * (H - x.y()) / (H * H);
    worst_u = std::max(worst_u, std::abs(s.velocity()[0][c] - ue));
    worst_v = std::max(worst_v, std::abs(s.velocity()[1][c]));
    const int k = x.x() < x0 ? 0 : 1;
    const double p = s.pressure()[c];
    sx[k] += x.x();
    sp[k] += p;
    sxx[k] += x.x() * x.x();
    sxp[k] += x.x() * p;
    n[k] += 1.0;
  }
  double slope[2];
  for (int k = 0; k < 2; ++k) {
    slope[k] = (n[k] * sxp[k] - sx[k] * sp[k]) / (n[k] * sxx[k] - sx[k] * sx[k]);
  }
  const double u_max = 1.5 * U;
  std::printf(
      "poiseuille + jump: dp %.6g (Poiseuille %.6g + R U %.6g = %.6g, rel. err %.2e), far-field "
      "dp/dx up %.6g down %.6g (exact %.6g), max|u-u_exact|/u_max %.2e, max|v|/u_max %.2e "
      "(%d it)\n",
      dp, g * L, R * U, expected, dp / expected - 1.0, -slope[0], -slope[1], g, worst_u / u_max,
      worst_v / u_max, r.outer_iterations);
  EXPECT_NEAR(dp, expected, 0.01 * expected);
  EXPECT_NEAR(-slope[0], g, 0.01 * g);
  EXPECT_NEAR(-slope[1], g, 0.01 * g);
  EXPECT_LE(worst_u, 0.01 * u_max);
  EXPECT_LE(worst_v, 0.01 * u_max);
}

TEST(PorousJump, BadInputThrowsInputError) {
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 0.2, 10, 4, 1.0, false, 0.5});
  const auto& zone = m.find_zone("filter")->faces;
  FluidParams prm;
  BoundaryConditions bcs(m);
  FluidSolver s(m, prm, bcs);
  EXPECT_THROW(s.set_porous_jump(zone, {-1e-8, 1e-3, 0.0}), InputError);  // K < 0
  EXPECT_THROW(s.set_porous_jump(zone, {0.0, 1e-3, 0.0}), InputError);    // K = 0
  EXPECT_THROW(s.set_porous_jump(zone, {1e-8, 0.0, 0.0}), InputError);    // t = 0
  EXPECT_THROW(s.set_porous_jump(zone, {1e-8, 1e-3, -1.0}), InputError);  // C2 < 0
  EXPECT_THROW(s.set_porous_jump(zone, {std::nan(""), 1e-3, 0.0}), InputError);
  EXPECT_THROW(s.set_porous_jump(std::vector<Index>{}, {1e-8, 1e-3, 0.0}), InputError);
  EXPECT_THROW(s.set_porous_jump(std::vector<Index>{m.n_internal_faces()}, {1e-8, 1e-3, 0.0}),
               InputError);  // a boundary face
  std::vector<Index> twice(zone);
  twice.push_back(zone.front());
  EXPECT_THROW(s.set_porous_jump(twice, {1e-8, 1e-3, 0.0}), InputError);
  // Half the filter: the flow passes around it, the zone does not separate the domain.
  const std::vector<Index> half(zone.begin(), zone.begin() + static_cast<long>(zone.size() / 2));
  EXPECT_THROW(s.set_porous_jump(half, {1e-8, 1e-3, 0.0}), InputError);
  try {
    s.set_porous_jump(zone, {-1e-8, 1e-3, 0.0});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("permeability"), std::string::npos) << e.what();
  }
  FluidParams p2 = prm;
  p2.order = 2;
  FluidSolver s2(m, p2, bcs);
  try {
    s2.set_porous_jump(zone, {1e-8, 1e-3, 0.0});
    ADD_FAILURE() << "order 2 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid.order"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(s.set_porous_jump(zone, {1e-8, 1e-3, 0.0}));
}

}  // namespace
}  // namespace frazil::fluid
