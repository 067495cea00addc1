// Several porous jump zones in one case (src/fluid/porous_jump.hpp, FluidSolver::set_porous_jumps):
// two thin media across a 2D channel in series, each with its own law
// J_k = (mu t/K_k) U + 1/2 C2_k rho t U^2.
//
// (a) Plug flow (symmetry walls, uniform inlet U, p = 0 at the outlet). Exact: u = (U, 0)
//     everywhere and p piecewise constant, J1 + J2 before the first zone, J2 between them, 0
//     after (no viscous loss in plug flow); the first zone Darcy only, the second with an
//     inertial part. Gates as test_porous_jump.cpp's: inlet-outlet drop and each zone's jump to
//     1 %, cell pressures within 0.1 % of J1 + J2 of their region's constant, velocity within
//     0.1 % of U; on quads and on split triangles.
// (b) Poiseuille channel (no-slip walls, parabolic inlet, Stokes flow) with two Darcy media,
//     R_k H / mu = 1e4 and 5e3: as in test_porous_jump.cpp each medium adds R_k U + O(mu U/H)
//     (the wall layers of its flattened profile, 10-16 mu U/H each), so dp = 12 mu U L/H^2 +
//     (R1 + R2) U to 1 %. The mean jump over each zone is exactly R_k Q/H for a Darcy medium
//     (the integral of R u_n over the section is R Q); Q is the midpoint rule of the parabola
//     on the inlet faces, U H (1 + h^2/(2 H^2)): gate 1e-6 relative (the outer tolerance).
// (c) Two halves of a screen as two zones in parallel: neither separates the domain alone
//     (InputError), both together do, and with the same law they give the single screen's plug
//     flow jump (1 %). Zones sharing a face throw InputError naming both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "porous_channel.hpp"
#include "zoned_channel.hpp"

namespace frazil::fluid {
namespace {

constexpr double kMu = 1e-3, kRho = 1000.0, kT = 1e-3;

struct SeriesPlug {
  double dp, jump1, jump2, worst_p, worst_u, worst_v;
  bool converged;
};

SeriesPlug series_plug_flow(bool triangles) {
  const double L = 1.0, H = 0.2, U = 0.01;
  const double K1 = 1e-8, K2 = 2e-8, c2 = 1e4;  // J1 = 1 Pa; J2 = 0.5 Pa Darcy + 0.5 Pa inertial
  const double x1 = 0.25, x2 = 0.75;
  const double J1 = kMu * kT / K1 * U;
  const double J2 = kMu * kT / K2 * U + 0.5 * c2 * kRho * kT * U * U;
  const mesh::Mesh base = mesh::make_channel_2d({L, H, 40, 8, 1.0, triangles, std::nullopt});
  const mesh::Mesh m = with_zones(base, {{"screen1", "screen", faces_on_line_x(base, x1)},
                                         {"screen2", "screen", faces_on_line_x(base, x2)}});
  FluidSolver s(m, tight_params(kRho, kMu, 1e-10, 1e-10), plug_flow_bcs(m, U));
  s.set_porous_jumps({{"screen1", m.face_zones()[0].faces, {K1, kT, 0.0}},
                      {"screen2", m.face_zones()[1].faces, {K2, kT, c2}}});
  const StepReport r = s.solve_steady();
  SeriesPlug out{};
  out.converged = r.converged;
  out.dp = s.pressure_drop("inlet", "outlet");
  out.jump1 = s.pressure_drop_across_zone("screen1");
  out.jump2 = s.pressure_drop_across_zone("screen2");
  for (Index c = 0; c < m.n_cells(); ++c) {
    const double x = m.cell_centroid(c).x();
    const double exact = x < x1 ? J1 + J2 : (x < x2 ? J2 : 0.0);
    out.worst_p = std::max(out.worst_p, std::abs(s.pressure()[c] - exact) / (J1 + J2));
    out.worst_u = std::max(out.worst_u, std::abs(s.velocity()[0][c] - U) / U);
    out.worst_v = std::max(out.worst_v, std::abs(s.velocity()[1][c]) / U);
  }
  std::printf(
      "two zones in series, plug flow on %s: dp %.6g (exact %.6g), jumps %.6g (exact %.6g) and "
      "%.6g (exact %.6g), max|p-p_exact|/(J1+J2) %.2e, max|u-U|/U %.2e, max|v|/U %.2e (%d it)\n",
      triangles ? "triangles" : "quads", out.dp, J1 + J2, out.jump1, J1, out.jump2, J2, out.worst_p,
      out.worst_u, out.worst_v, r.outer_iterations);
  EXPECT_TRUE(out.converged);
  EXPECT_NEAR(out.dp, J1 + J2, 0.01 * (J1 + J2));
  EXPECT_NEAR(out.jump1, J1, 0.01 * J1);
  EXPECT_NEAR(out.jump2, J2, 0.01 * J2);
  EXPECT_LE(out.worst_p, 1e-3);
  EXPECT_LE(out.worst_u, 1e-3);
  EXPECT_LE(out.worst_v, 1e-3);
  return out;
}

TEST(PorousJumpZones, TwoZonesInSeriesPlugFlowQuads) {
  series_plug_flow(false);
}

TEST(PorousJumpZones, TwoZonesInSeriesPlugFlowTriangles) {
  series_plug_flow(true);
}

TEST(PorousJumpZones, TwoZonesInSeriesPoiseuilleDropIsPoiseuillePlusBothJumps) {
  const double L = 10.0, H = 1.0, U = 0.01, mu = 1.0, rho = 1.0;
  const double x1 = 3.0, x2 = 7.0;
  const double R1 = 1e4 * mu / H, R2 = 5e3 * mu / H;
  const double t = 1e-2;
  const Index nx = 100, ny = 12;
  const mesh::Mesh base = mesh::make_channel_2d({L, H, nx, ny, 1.0, false, std::nullopt});
  const mesh::Mesh m = with_zones(base, {{"first", "screen", faces_on_line_x(base, x1)},
                                         {"second", "screen", faces_on_line_x(base, x2)}});
  FluidParams prm = tight_params(rho, mu, 1e-10, 1e-10);
  prm.relax_velocity = 0.8;
  prm.relax_pressure = 0.3;
  BoundaryConditions bcs(m);
  bcs.set("inlet", parabolic_inlet(m, "inlet", U));
  FluidSolver s(m, prm, bcs);
  s.set_porous_jumps({{"first", m.face_zones()[0].faces, {mu * t / R1, t, 0.0}},
                      {"second", m.face_zones()[1].faces, {mu * t / R2, t, 0.0}}});
  const StepReport r = s.solve_steady();
  EXPECT_TRUE(r.converged);
  const double h = H / static_cast<double>(ny);
  const double q = U * H * (1.0 + h * h / (2.0 * H * H));  // midpoint rule of the parabola
  const double poiseuille = 12.0 * mu * U * L / (H * H);
  const double expected = poiseuille + (R1 + R2) * U;
  const double dp = s.pressure_drop("inlet", "outlet");
  const double j1 = s.pressure_drop_across_zone("first"),
               j2 = s.pressure_drop_across_zone("second");
  std::printf(
      "two zones in series, Poiseuille: dp %.6g (Poiseuille %.6g + R1 U %.6g + R2 U %.6g = %.6g, "
      "rel. err %.2e); mean jumps %.8g and %.8g (R Q/H %.8g and %.8g) (%d it)\n",
      dp, poiseuille, R1 * U, R2 * U, expected, dp / expected - 1.0, j1, j2, R1 * q / H, R2 * q / H,
      r.outer_iterations);
  EXPECT_NEAR(dp, expected, 0.01 * expected);
  EXPECT_NEAR(j1, R1 * q / H, 1e-6 * R1 * q / H);
  EXPECT_NEAR(j2, R2 * q / H, 1e-6 * R2 * q / H);
}

TEST(PorousJumpZones, HalvesInParallelSeparateTheDomainOnlyTogether) {
  const double L = 1.0, H = 0.2, U = 0.01, K = 1e-8;
  const double J = kMu * kT / K * U;
  const mesh::Mesh base = mesh::make_channel_2d({L, H, 40, 8, 1.0, false, std::nullopt});
  const mesh::Mesh m =
      with_zones(base, {{"upper", "screen", faces_on_line_x(base, 0.5, H / 2)},
                        {"lower", "screen", faces_on_line_x(base, 0.5, -1, H / 2)}});
  const auto& upper = m.face_zones()[0].faces;
  const auto& lower = m.face_zones()[1].faces;
  ASSERT_EQ(upper.size(), 4u);
  ASSERT_EQ(lower.size(), 4u);
  FluidSolver s(m, tight_params(kRho, kMu, 1e-10, 1e-10), plug_flow_bcs(m, U));
  EXPECT_THROW(s.set_porous_jumps({{"upper", upper, {K, kT, 0.0}}}), InputError);
  try {
    s.set_porous_jumps({{"lower", lower, {K, kT, 0.0}}});
    ADD_FAILURE() << "half a screen accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'lower'"), std::string::npos) << e.what();
  }
  std::vector<Index> shared(lower);
  shared.push_back(upper.front());
  try {
    s.set_porous_jumps({{"upper", upper, {K, kT, 0.0}}, {"lower", shared, {K, kT, 0.0}}});
    ADD_FAILURE() << "a face in two zones accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'upper'"), std::string::npos) << what;
    EXPECT_NE(what.find("'lower'"), std::string::npos) << what;
  }
  EXPECT_THROW(
      s.set_porous_jumps({{"upper", upper, {K, kT, 0.0}}, {"lower", lower, {-K, kT, 0.0}}}),
      InputError);
  s.set_porous_jumps({{"upper", upper, {K, kT, 0.0}}, {"lower", lower, {K, kT, 0.0}}});
  const StepReport r = s.solve_steady();
  EXPECT_TRUE(r.converged);
  const double dp = s.pressure_drop("inlet", "outlet");
  std::printf("two halves in parallel: dp %.6g (exact %.6g), jumps %.6g and %.6g (%d it)\n", dp, J,
              s.pressure_drop_across_zone("upper"), s.pressure_drop_across_zone("lower"),
              r.outer_iterations);
  EXPECT_NEAR(dp, J, 0.01 * J);
  EXPECT_NEAR(s.pressure_drop_across_zone("upper"), J, 0.01 * J);
  EXPECT_NEAR(s.pressure_drop_across_zone("lower"), J, 0.01 * J);
  // Parameters change by name; an unknown name is an error.
  EXPECT_THROW(s.set_porous_jump_params("middle", {K, kT, 0.0}), InputError);
  EXPECT_THROW(s.set_porous_jump_params("upper", {K, -kT, 0.0}), InputError);
  EXPECT_NO_THROW(s.set_porous_jump_params("upper", {2 * K, kT, 0.0}));
  EXPECT_EQ(s.porous_jump()->params(0).permeability, 2 * K);
}

}  // namespace
}  // namespace frazil::fluid
