// By-pass valve zone (src/fluid/valve.hpp) in a 2D channel with slip walls (plug flow: no
// viscous loss, so the only pressure losses are the zones' jumps and the fluid's inertia).
//
// (a) Valve in series with a Darcy screen (R_s), driven by a pressure inlet p_in(t) that ramps
//     up to P, holds, and ramps down to 0; p = 0 at the outlet. The flow obeys
//       p_in(t) = R_s u + J_v(u) + rho L du/dt,
//     J_v the valve's law: shut R_sh u, open R_o u + zeta rho u^2/2 (valve.hpp). The time scale
//     tau = rho L / (R_s + dJ_v/du) is ~2 ms, a fifth of the step, so each step is
//     quasi-steady up to the inertia term rho L du/dt, which the test adds to first order
//     (du/dt of the quasi-steady solution; the neglected part is O((tau/T)^2) of it).
//     - Shut: the flow through the valve is dp / R_sh (1 %), below 1e-6 of the open flow at the
//       cracking pressure, and the whole p_in sits across the valve (1e-6), but for the step in
//       which the re-seated valve stops the column, whose dp adds rho L du/dt; so it opens after
//       the first step ending at t >= t_c = dp_c T1 / P.
//     - Open on the plateau (20 tau long): u solves (R_s + R_o) u + zeta rho u^2/2 = P, to 1e-4,
//       and the valve's dp J_v(u) < dp_c: it stays open (hysteresis).
//     - Ramp down: dp = J_v(u) with u from p_in - rho L du/dt (0.5 %); the valve re-seats after
//       the first step whose dp < dp_r, the analytic crossing t_r lying in that step; then
//       p_in (< dp_c, > dp_r when it re-seats) sits across it again and it stays shut.
//     In every step the state after the update is "dp >= dp_c" when it was shut and
//     "dp >= dp_r" when it was open.
// (b) By-pass: the channel splits into two equal branches (a thin slip baffle between them),
//     a Darcy filter (R_f) across the upper one and the valve across the lower one, driven by
//     the filter's pressure difference (pressure_zone); the inlet velocity U ramps up from 0,
//     then holds. Shut: all the flow passes the filter at u_f = 2U, and the cells either side
//     of it differ by the jump 2 R_f U plus the accelerating column's rho (2 dU/dt) dx over the
//     cell spacing dx; the valve opens after the first step ending at t >= t_c,
//     2 R_f U(t_c) + rho (2 dU/dt) dx = dp_c. Measured: 1.4e-4 dp_c (0.014 Pa) beyond these two
//     terms, growing with U (about 1e-2 of the branch's dynamic pressure: the flow past the
//     dead-ended lower branch is not exactly uniform at the filter); gate 1e-3 dp_c, a tenth of
//     dp's change in one step (2 R_f (dU/dt) dt = 1e-2 dp_c), which opening in the right step
//     needs. Open and steady: the branches' total-pressure losses are equal (inviscid split:
//     slip walls, equal dynamic pressures on either side of each zone),
//     R_f u_f = R_o u_v + zeta rho u_v^2/2 with u_f + u_v = 2U, a quadratic for u_v. The flow
//     through each branch differs from it by 6.0e-5, 1.3e-5 and 1.2e-5 of the inlet flow on
//     40x4, 80x8 and 160x16 cells: the discretisation, and a remainder (~1e-5) that does not
//     fall with h, the viscous loss of the flow dividing and merging at the baffle (about 7 mPa
//     of the 100 Pa jumps; docs/validation/fluid.md, "By-pass valve zone"). Gate on 80x8: 1e-4
//     of the inlet flow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/valve.hpp"
#include "fluid/zone_upstream_side.hpp"
#include "mesh/baffle.hpp"
#include "porous_channel.hpp"
#include "zoned_channel.hpp"

namespace frazil::fluid {
namespace {

// The positive root of a u^2 + b u - c = 0 (a, c > 0), without cancellation.
double positive_root(double a, double b, double c) {
  return 2.0 * c / (b + std::sqrt(b * b + 4.0 * a * c));
}

OrientedZone oriented(const mesh::Mesh& m, const std::string& name,
                      const std::vector<Index>& all_zone_faces) {
  const mesh::FaceZone* z = nullptr;
  for (const mesh::FaceZone& candidate : m.face_zones())
    if (candidate.name == name) z = &candidate;
  EXPECT_NE(z, nullptr) << name;
  return {name, z->faces, upstream_signs(m, all_zone_faces, *m.find_patch("inlet"), z->faces)};
}

// The shut valve's resistance, 1e7 times the open one's, leaves a round-off floor of ~1e-8 in
// the normalised residuals: the outer tolerance sits above it.
FluidParams transient_params(double rho, double mu) {
  FluidParams prm = tight_params(rho, mu, 1e-7, 1e-10);
  prm.algorithm = "simple";
  prm.time_scheme = "bdf1";
  prm.max_outer_iterations = 200;
  return prm;
}

TEST(Valve, JumpLawsFollowTheDocumentedScales) {
  const ValveParams p{3000.0, 500.0, 2.0};
  const double rho = 1000.0, mu = 1e-3;
  const ValveJumpLaws laws = valve_jump_laws(p, rho, mu);
  const double b = 0.5 * p.loss_coefficient * rho;
  const double u_c = std::sqrt(p.cracking_pressure / b);
  EXPECT_NEAR(laws.open_resistance * u_c, 1e-3 * p.cracking_pressure, 1e-12 * p.cracking_pressure);
  // The open valve at u_o carries dp_c; the shut one leaks 1e-7 of that flow at dp_c.
  const double u_o = laws.open_speed;
  EXPECT_NEAR(laws.open_resistance * u_o + b * u_o * u_o, p.cracking_pressure,
              1e-12 * p.cracking_pressure);
  EXPECT_NEAR(p.cracking_pressure / laws.shut_resistance / u_o, 1e-7, 1e-19);
  // As porous jump parameters: R = mu t / K, C2 t = zeta.
  EXPECT_NEAR(mu * laws.open.thickness / laws.open.permeability, laws.open_resistance,
              1e-12 * laws.open_resistance);
  EXPECT_NEAR(laws.open.inertial_resistance * laws.open.thickness, p.loss_coefficient, 1e-12);
  EXPECT_NEAR(mu * laws.shut.thickness / laws.shut.permeability, laws.shut_resistance,
              1e-12 * laws.shut_resistance);
  EXPECT_EQ(laws.shut.inertial_resistance, 0.0);
  EXPECT_THROW(valve_jump_laws({0.0, 0.0, 2.0}, rho, mu), InputError);
  EXPECT_THROW(valve_jump_laws({3000.0, 3001.0, 2.0}, rho, mu), InputError);  // reseat > crack
  EXPECT_THROW(valve_jump_laws({3000.0, -1.0, 2.0}, rho, mu), InputError);
  EXPECT_THROW(valve_jump_laws({3000.0, 500.0, 0.0}, rho, mu), InputError);
  EXPECT_NO_THROW(valve_jump_laws({3000.0, 3000.0, 2.0}, rho, mu));  // no hysteresis
}

// The generator's vertical faces have their owners at lower x: from the inlet both zones of a
// series point downstream (+1), from the outlet upstream (-1); a half zone has no upstream side.
TEST(Valve, UpstreamSidesComeFromThePatchAcrossZonesInSeries) {
  const mesh::Mesh base = mesh::make_channel_2d({1.0, 0.2, 20, 4, 1.0, false, std::nullopt});
  const std::vector<Index> first = faces_on_line_x(base, 0.25),
                           second = faces_on_line_x(base, 0.75);
  std::vector<Index> all = first;
  all.insert(all.end(), second.begin(), second.end());
  for (const std::vector<Index>* zone : {&first, &second}) {
    for (const int s : upstream_signs(base, all, *base.find_patch("inlet"), *zone)) EXPECT_EQ(s, 1);
    for (const int s : upstream_signs(base, all, *base.find_patch("outlet"), *zone))
      EXPECT_EQ(s, -1);
  }
  const std::vector<Index> half(first.begin(), first.begin() + 2);
  EXPECT_THROW(upstream_signs(base, half, *base.find_patch("inlet"), half), InputError);
}

TEST(Valve, InSeriesWithAScreenUnderAPressureRamp) {
  // A viscous liquid (mu = 0.1 Pa s: cell Reynolds number <= 8); the plug flow does not depend on
  // mu. (With mu = 1e-3, cell Re ~ 400, transient SIMPLE diverges with a pressure inlet and a
  // porous jump zone, valve or plain screen alike; a velocity inlet converges.)
  const double rho = 1000.0, mu = 0.1;
  const double L = 0.01, H = 0.002;
  const double R_s = 2000.0, t_s = 1e-3;  // screen [Pa s/m]
  const ValveParams vp{3000.0, 500.0, 2.0};
  const double P = 6000.0, T1 = 2.01, t2 = 3.0, t3 = 5.0, t_end = 5.5, dt = 0.01;
  auto p_in = [&](double t) {
    if (t < T1) return P * t / T1;
    if (t < t2) return P;
    if (t < t3) return P * (t3 - t) / (t3 - t2);
    return 0.0;
  };
  const mesh::Mesh base = mesh::make_channel_2d({L, H, 20, 4, 1.0, false, std::nullopt});
  const mesh::Mesh m = with_zones(base, {{"screen", "screen", faces_on_line_x(base, 0.0025)},
                                         {"valve", "valve", faces_on_line_x(base, 0.005)}});
  std::vector<Index> all = m.face_zones()[0].faces;
  all.insert(all.end(), m.face_zones()[1].faces.begin(), m.face_zones()[1].faces.end());
  Valve valve(oriented(m, "valve", all), {}, vp, rho, mu);
  const ValveJumpLaws& laws = valve.laws();
  const double b = 0.5 * vp.loss_coefficient * rho, R_o = laws.open_resistance;
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::pressure_inlet([&](const Vec3&, Real t) { return p_in(t); }));
  bcs.set("bottom", PatchBc::symmetry());
  bcs.set("top", PatchBc::symmetry());
  FluidSolver s(m, transient_params(rho, mu), bcs);
  s.set_porous_jumps(
      {{"screen", m.face_zones()[0].faces, {mu * t_s / R_s, t_s, 0.0}}, valve.porous_jump_zone()});

  const double t_c = vp.cracking_pressure * T1 / P;
  // Re-seating: dp = J_v(u_r) = dp_r on the ramp down, where p_in - rho L du/dt = R_s u + J_v.
  const double u_r = positive_root(b, R_o, vp.reseat_pressure);
  const double dpdt_down = -P / (t3 - t2);
  const double dudt_r = dpdt_down / (R_s + R_o + 2.0 * b * u_r);
  const double p_r = R_s * u_r + vp.reseat_pressure + rho * L * dudt_r;
  const double t_r = t2 + (P - p_r) / P * (t3 - t2);
  std::printf("analytic: opens at t_c = %.6g s, re-seats at t_r = %.6g s (p_in %.6g Pa)\n", t_c,
              t_r, p_r);
  // The crossings lie well inside a step, so the inertia estimate cannot move them to the next.
  auto inside = [&](double t) { return std::min(std::fmod(t, dt), dt - std::fmod(t, dt)); };
  ASSERT_GT(inside(t_c), 0.2 * dt);
  ASSERT_GT(inside(t_r), 0.2 * dt);
  ASSERT_LT(p_r, vp.cracking_pressure);  // once re-seated it stays shut

  const double q_open_at_cracking = laws.open_speed * H;
  double worst_leak = 0.0, worst_leak_law = 0.0, worst_ramp = 0.0, max_open_dp = 0.0;
  double plateau_u = 0.0, plateau_dp = 0.0;
  bool was_open = false;
  long stop_step = -1;
  double worst_shut_dp = 0.0, hammer_dp = 0.0;
  std::vector<ValveEvent> events;
  const long steps = std::lround(t_end / dt);
  for (long n = 1; n <= steps; ++n) {
    const StepReport r = s.step(dt);
    ASSERT_TRUE(r.converged) << "step " << n;
    const double t = s.time();
    const bool changed = valve.update(s);
    const double dp = valve.pressure_difference(), q = valve.flow_rate(), u = q / H;
    if (changed) events.push_back(valve.events().back());
    if (!was_open) {
      // Shut during the step: the leak law and its bound; the whole p_in sits across the valve,
      // but for the step in which the re-seated valve stops the column (its dp then adds the
      // column's deceleration, rho L du/dt).
      worst_leak = std::max(worst_leak, std::abs(q) / q_open_at_cracking);
      // (Not where p_in is round-off: the end of the ramp, t = t3 up to an ulp, and after it.)
      // In the step that stops the column the leak (1e-7 m/s) is resolved only to the outer
      // tolerance times the column's speed before (~1e-7 m/s), so the law is checked elsewhere.
      if (p_in(t) > 1e-3 * vp.cracking_pressure) {
        if (n == stop_step) {
          hammer_dp = dp;
        } else {
          worst_leak_law = std::max(worst_leak_law, std::abs(u * laws.shut_resistance / dp - 1.0));
          worst_shut_dp = std::max(worst_shut_dp, std::abs(dp / p_in(t) - 1.0));
        }
      }
      // It opens exactly when dp reaches the cracking pressure, else it keeps its state.
      EXPECT_EQ(valve.is_open(), dp >= vp.cracking_pressure) << "t = " << t;
    } else {
      max_open_dp = std::max(max_open_dp, dp);
      EXPECT_EQ(valve.is_open(), dp >= vp.reseat_pressure) << "t = " << t;
      if (std::abs(t - t2) < 0.5 * dt) {
        plateau_u = u;
        plateau_dp = dp;
      }
      if (t > t2 + 5 * dt) {
        // Quasi-steady with the first-order inertia term of the ramp.
        const double u_qs = positive_root(b, R_s + R_o, p_in(t));
        const double dudt = dpdt_down / (R_s + R_o + 2.0 * b * u_qs);
        const double u_ref = positive_root(b, R_s + R_o, p_in(t) - rho * L * dudt);
        const double dp_ref = R_o * u_ref + b * u_ref * u_ref;
        worst_ramp = std::max(worst_ramp, std::abs(dp / dp_ref - 1.0));
      }
    }
    if (changed && !valve.is_open()) stop_step = n + 1;
    was_open = valve.is_open();
  }
  const double u_plateau = positive_root(b, R_s + R_o, P);
  const double dp_plateau = R_o * u_plateau + b * u_plateau * u_plateau;
  std::printf("valve in series: events");
  for (const ValveEvent& e : events)
    std::printf(" %s at %.4g s", e.opened ? "open" : "shut", e.time);
  std::printf(
      "; shut: max leak / open flow at dp_c %.3e, max|u R_sh/dp - 1| %.2e, max|dp/p_in - 1| %.2e "
      "(dp %.6g Pa in the step that stops the column); plateau u %.8g (exact "
      "%.8g), valve dp %.8g (exact %.8g, < dp_c %.6g); ramp down max|dp/dp_ref - 1| %.2e; max "
      "open dp %.6g\n",
      worst_leak, worst_leak_law, worst_shut_dp, hammer_dp, plateau_u, u_plateau, plateau_dp,
      dp_plateau, vp.cracking_pressure, worst_ramp, max_open_dp);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(events[0].opened);
  EXPECT_GE(events[0].time, t_c);
  EXPECT_LT(events[0].time, t_c + dt);
  EXPECT_FALSE(events[1].opened);
  EXPECT_GE(events[1].time, t_r);
  EXPECT_LT(events[1].time, t_r + dt);
  EXPECT_LE(worst_leak, 1e-6);
  EXPECT_LE(worst_leak_law, 0.01);
  EXPECT_LE(worst_shut_dp, 1e-6);
  EXPECT_LT(hammer_dp, vp.cracking_pressure);
  EXPECT_NEAR(plateau_u, u_plateau, 1e-4 * u_plateau);
  EXPECT_NEAR(plateau_dp, dp_plateau, 1e-4 * dp_plateau);
  EXPECT_LT(max_open_dp, vp.cracking_pressure);  // open below the cracking pressure: hysteresis
  EXPECT_LE(worst_ramp, 0.005);
  EXPECT_FALSE(valve.is_open());
}

// (b), for a valve of parameters vp; the open valve's steady law is J_v(u) = open_law(u).
void bypass_opens_and_splits(const ValveParams& vp, const std::function<double(double)>& open_law) {
  const double rho = 1000.0, mu = 0.01;
  const double L = 0.2, H = 0.02, x_zone = 0.1;
  const double R_f = 1000.0, t_f = 1e-3;
  const double U1 = 0.1, T1 = 2.01, t_end = 3.0, dt = 0.01;
  auto inlet_speed = [&](double t) { return t < T1 ? U1 * t / T1 : U1; };
  const mesh::Mesh base = mesh::make_channel_2d({L, H, 80, 8, 1.0, false, std::nullopt});
  const mesh::Mesh zoned =
      with_zones(base, {{"island", "baffle",
                         internal_faces_where(base,
                                              [&](const Vec3& c) {
                                                return std::abs(c.y() - H / 2) < 1e-9 &&
                                                       c.x() > 0.05 && c.x() < 0.15;
                                              })},
                        {"filter", "filter", faces_on_line_x(base, x_zone, H / 2)},
                        {"valve", "valve", faces_on_line_x(base, x_zone, -1.0, H / 2)}});
  const mesh::Mesh m = mesh::split_zone_into_baffle(zoned, "island", "island_a", "island_b");
  std::vector<Index> all = m.face_zones()[0].faces;
  all.insert(all.end(), m.face_zones()[1].faces.begin(), m.face_zones()[1].faces.end());
  const OrientedZone filter = oriented(m, "filter", all);
  Valve valve(oriented(m, "valve", all), filter, vp, rho, mu);
  EXPECT_EQ(valve.sensing_zone(), "filter");
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::velocity_inlet(
                       [&](const Vec3&, Real t) { return Vec3(inlet_speed(t), 0.0, 0.0); }));
  for (const char* wall : {"bottom", "top", "island_a", "island_b"})
    bcs.set(wall, PatchBc::symmetry());
  FluidSolver s(m, transient_params(rho, mu), bcs);
  s.set_porous_jumps(
      {{"filter", filter.faces, {mu * t_f / R_f, t_f, 0.0}}, valve.porous_jump_zone()});

  const double dx = L / 80.0;                      // cell spacing across the filter
  const double column = rho * 2.0 * U1 / T1 * dx;  // the accelerating column's dp over dx
  const double t_c = (vp.cracking_pressure - column) / (2.0 * R_f) / U1 * T1;
  std::vector<ValveEvent> events;
  const long steps = std::lround(t_end / dt);
  double worst_shut = 0.0, worst_shut_time = 0.0;
  for (long n = 1; n <= steps; ++n) {
    const StepReport r = s.step(dt);
    ASSERT_TRUE(r.converged) << "step " << n;
    const bool open_during_step = valve.is_open();
    if (valve.update(s)) events.push_back(valve.events().back());
    if (!open_during_step) {
      // Shut: the filter carries everything; its dp is 2 R_f U up to the discretisation.
      const double dp_f = 2.0 * R_f * inlet_speed(s.time()) + (s.time() < T1 ? column : 0.0);
      const double e = std::abs(valve.pressure_difference() - dp_f) / vp.cracking_pressure;
      if (e > worst_shut) worst_shut_time = s.time();
      worst_shut = std::max(worst_shut, e);
    }
  }
  const double U = U1;
  // R_f (2U - u_v) = J_v(u_v): J_v rises with u_v, the left side falls, one root in (0, 2U).
  double lo = 0.0, hi = 2.0 * U;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (R_f * (2.0 * U - mid) > open_law(mid) ? lo : hi) = mid;
  }
  const double u_v = 0.5 * (lo + hi);
  const double u_f = 2.0 * U - u_v;
  const double q_valve = valve.flow_rate(), q_filter = upstream_flow_rate(s, filter);
  const double q_in = U * H;
  std::printf("by-pass: ");
  for (const ValveEvent& e : events)
    std::printf("%s at %.4g s (t_c %.6g), ", e.opened ? "open" : "shut", e.time, t_c);
  std::printf(
      "shut: max|dp_f - 2 R_f U - rho 2U' dx|/dp_c %.2e at t = %.3g s; steady split: valve %.6g "
      "filter %.6g of "
      "%.6g m^2/s "
      "(analytic %.6g, %.6g), errors %.2e and %.2e of Q; filter dp %.6g (analytic %.6g)\n",
      worst_shut, worst_shut_time, q_valve, q_filter, q_in, u_v * H / 2, u_f * H / 2,
      (q_valve - u_v * H / 2) / q_in, (q_filter - u_f * H / 2) / q_in, valve.pressure_difference(),
      R_f * u_f);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events[0].opened);
  EXPECT_GE(events[0].time, t_c);
  EXPECT_LT(events[0].time, t_c + dt);
  EXPECT_LE(worst_shut, 1e-3);
  EXPECT_NEAR(q_valve, u_v * H / 2, 1e-4 * q_in);
  EXPECT_NEAR(q_filter, u_f * H / 2, 1e-4 * q_in);
  EXPECT_NEAR(q_valve + q_filter, q_in, 1e-6 * q_in);
}

TEST(Valve, ByPassOpensOnTheFilterPressureDropAndSplitsTheFlow) {
  const ValveParams vp{100.0, 30.0, 20.0};
  const ValveJumpLaws laws = valve_jump_laws(vp, 1000.0, 0.01);
  const double b = 0.5 * vp.loss_coefficient * 1000.0, R_o = laws.open_resistance;
  bypass_opens_and_splits(vp, [&](double u) { return R_o * u + b * u * u; });
}

// The relief characteristic: the open law adds the spring's preload at the reseat pressure,
// dp_r u / sqrt(u^2 + u_s^2), u_s = 1e-2 u_c (valve.hpp); the split follows it. zeta = 14 puts
// the split near even (the preload's 30 Pa and the orifice's 70 Pa at u_v = U against the
// filter's 100 Pa), where the branches' dynamic pressures are equal and the steady split is the
// equality of the jumps; an uneven split adds the difference of the branch dynamic pressures at
// the division and a mixing loss at the merge (2 Pa for 0.09 against 0.11 m/s), which (b)'s
// model leaves out. Without the preload the valve branch would carry 0.112 m/s of the 0.2.
TEST(Valve, ARelievingByPassSplitsTheFlowWithItsPreload) {
  ValveParams vp{100.0, 30.0, 14.0};
  vp.characteristic = ValveCharacteristic::relief;
  const double rho = 1000.0;
  const ValveJumpLaws laws = valve_jump_laws(vp, rho, 0.01);
  const double u_c = std::sqrt(2.0 * vp.cracking_pressure / (rho * vp.loss_coefficient));
  EXPECT_EQ(laws.open.preload, vp.reseat_pressure);
  EXPECT_DOUBLE_EQ(laws.open.preload_speed, 1e-2 * u_c);
  EXPECT_EQ(laws.shut.preload, 0.0);
  const double b = 0.5 * vp.loss_coefficient * rho, R_o = laws.open_resistance;
  const double u_s = 1e-2 * u_c;
  bypass_opens_and_splits(vp, [&](double u) {
    return vp.reseat_pressure * u / std::hypot(u, u_s) + R_o * u + b * u * u;
  });
}

}  // namespace
}  // namespace frazil::fluid
