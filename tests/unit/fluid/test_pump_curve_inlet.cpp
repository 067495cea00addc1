// Pump-curve inlet (src/fluid/pump_curve_inlet.hpp) against an analytic circuit: plug flow
// (symmetry walls) through a channel with a porous block of length Lb, so the system's
// resistance is known in closed form, Darcy dp = (mu Lb / (K H)) Q (per unit depth, Q = U H),
// Forchheimer dp = a Q + b Q^2 with b = beta Lb / H^2. The operating point of the quadratic
// pump curve dp0 (1 - (Q/Q0)^2) = a Q + b Q^2 is the positive root of
// (dp0/Q0^2 + b) Q^2 + a Q - dp0 = 0. The converged flow rate must match it to 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/pump_curve_inlet.hpp"

namespace frazil::fluid {
namespace {

constexpr Real kL = 1.0, kH = 0.1, kLb = 0.2, kMu = 1e-3, kK = 1e-4;
constexpr Real kDp0 = 0.05, kQ0 = 2e-3;  // Pa, m^2/s: Q* / Q0 ~ 0.68 for Darcy

Real positive_root(Real a2, Real a1, Real a0) {  // a2 Q^2 + a1 Q + a0 = 0, a2 > 0 > a0
  return (-a1 + std::sqrt(a1 * a1 - 4 * a2 * a0)) / (2 * a2);
}

Real expected_q(Real beta) {
  const Real a = kMu * kLb / (kK * kH), b = beta * kLb / (kH * kH);
  return positive_root(kDp0 / (kQ0 * kQ0) + b, a, -kDp0);
}

struct Circuit {
  mesh::Mesh mesh = mesh::make_channel_2d({kL, kH, 50, 2, 1.0, false, std::nullopt});
  PumpCurveInlet pump;
  FluidSolver fluid;

  Circuit(Real beta, Real rho, const std::string& scheme, PumpCurveInletSettings settings)
      : pump(mesh, PumpCurve::quadratic(kDp0, kQ0), settings, rho),
        fluid(mesh, params(rho, scheme), bcs(mesh, pump)) {
    std::vector<Real> inv_k(static_cast<std::size_t>(mesh.n_cells()), 0.0), b(inv_k);
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      const Real x = mesh.cell_centroid(c).x();
      if (x > 0.4 && x < 0.6) {
        inv_k[c] = 1.0 / kK;
        b[c] = beta;
      }
    }
    fluid.set_porous_sink(inv_k, b);
    const Real u0 = pump.speed();
    fluid.set_initial_condition([u0](const Vec3&) { return Vec3(u0, 0, 0); },
                                [](const Vec3&) { return 0.0; });
  }
  static FluidParams params(Real rho, const std::string& scheme) {
    FluidParams prm;
    prm.density = rho;
    prm.viscosity = kMu;
    prm.time_scheme = scheme;
    prm.outer_tolerance = 1e-10;
    prm.max_outer_iterations = 100;
    prm.pressure_solver.rel_tolerance = 1e-8;
    return prm;
  }
  static BoundaryConditions bcs(const mesh::Mesh& m, const PumpCurveInlet& pump) {
    BoundaryConditions b(m);
    b.set("inlet", pump.boundary_condition());
    b.set("bottom", PatchBc::symmetry());
    b.set("top", PatchBc::symmetry());
    return b;
  }
};

TEST(PumpCurve, QuadraticCurveAndItsOperatingPoint) {
  const PumpCurve c = PumpCurve::quadratic(1000.0, 0.01);
  EXPECT_DOUBLE_EQ(c.shutoff_pressure(), 1000.0);
  EXPECT_DOUBLE_EQ(c.pressure_rise(0.005), 750.0);
  EXPECT_DOUBLE_EQ(c.max_flow_rate(), 0.01);
  // 1000 (1 - 1e4 Q^2) = 1e5 Q  ->  1e7 Q^2 + 1e5 Q - 1000 = 0
  EXPECT_NEAR(c.operating_point(1e5), positive_root(1e7, 1e5, -1000.0), 1e-12);
  EXPECT_DOUBLE_EQ(c.operating_point(0.0), 0.01);  // no resistance: free delivery
}

TEST(PumpCurve, TableInterpolatesAndExtendsItsEndSegments) {
  const PumpCurve c = PumpCurve::table({1.0, 2.0, 4.0}, {900.0, 800.0, 400.0});
  EXPECT_DOUBLE_EQ(c.pressure_rise(1.5), 850.0);
  EXPECT_DOUBLE_EQ(c.pressure_rise(3.0), 600.0);
  EXPECT_DOUBLE_EQ(c.shutoff_pressure(), 1000.0);  // first segment extended to Q = 0
  EXPECT_DOUBLE_EQ(c.max_flow_rate(), 6.0);        // last segment extended to dp = 0
  // dp = R Q with R = 200 meets the segment 800 - 200 (Q - 2): 1200 - 200 Q = 200 Q -> Q = 3.
  EXPECT_NEAR(c.operating_point(200.0), 3.0, 1e-10);
  // A table that reaches dp = 0 inside: free delivery at the crossing.
  EXPECT_DOUBLE_EQ(PumpCurve::table({0.0, 1.0, 2.0}, {10.0, 4.0, -2.0}).max_flow_rate(), 5.0 / 3.0);
}

TEST(PumpCurve, BadTablesAreRejectedNamingTheArray) {
  using A = PumpTableProblem::Array;
  EXPECT_EQ(check_pump_table({0.0, 1.0}, {10.0, 5.0}), std::nullopt);
  auto problem = check_pump_table({0.0, 1.0, 2.0}, {10.0, 5.0, 6.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->array, A::pressure_rise);
  EXPECT_NE(problem->message.find("decreasing"), std::string::npos) << problem->message;
  problem = check_pump_table({0.0, 2.0, 1.0}, {10.0, 5.0, 1.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->array, A::flow_rate);
  EXPECT_NE(problem->message.find("increasing"), std::string::npos) << problem->message;
  EXPECT_EQ(check_pump_table({0.0}, {10.0})->array, A::flow_rate);
  EXPECT_EQ(check_pump_table({0.0, 1.0}, {10.0})->array, A::pressure_rise);
  EXPECT_EQ(check_pump_table({-1.0, 1.0}, {10.0, 5.0})->array, A::flow_rate);
  EXPECT_THROW(PumpCurve::table({0.0, 1.0}, {1.0, 2.0}), InputError);
  EXPECT_THROW(PumpCurve::quadratic(0.0, 1.0), InputError);
  EXPECT_THROW(PumpCurve::quadratic(1.0, -1.0), InputError);
}

TEST(PumpCurveInlet, RejectsBadSettings) {
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 0.1, 4, 2, 1.0, false, std::nullopt});
  const PumpCurve c = PumpCurve::quadratic(1.0, 1e-3);
  PumpCurveInletSettings s;
  s.relaxation = 0.0;
  EXPECT_THROW(PumpCurveInlet(m, c, s, 1.0), InputError);
  s = {};
  s.inlet = "nowhere";
  EXPECT_THROW(PumpCurveInlet(m, c, s, 1.0), InputError);
  s = {};
  s.initial_flow_rate = 2e-3;  // above the free delivery
  EXPECT_THROW(PumpCurveInlet(m, c, s, 1.0), InputError);
  s = {};
  s.initial_flow_rate = 0.1 * 0.025;  // 0.0025000000000000005: Q0 up to rounding, clamped to Q0
  EXPECT_EQ(PumpCurveInlet(m, PumpCurve::quadratic(1.0, 0.0025), s, 1.0).flow_rate(), 0.0025);
  s = {};
  const PumpCurveInlet pump(m, c, s, 1.0);
  EXPECT_NEAR(pump.inlet_area(), 0.1, 1e-14);
  EXPECT_NEAR(pump.inertance(), 1.0 * 0.1 / (0.1 * 0.1), 1e-12);  // rho L / H
  EXPECT_DOUBLE_EQ(pump.flow_rate(), 1e-3);                       // starts at free delivery
}

// Steady: solve_steady, update, repeat (the resistance estimate is exact for Darcy).
TEST(PumpCurveInlet, SteadyDarcyCircuitReachesTheOperatingPoint) {
  PumpCurveInletSettings s;
  s.relaxation = 0.5;
  Circuit c(0.0, 1000.0, "bdf1", s);
  for (int k = 0; k < 40; ++k) {
    ASSERT_TRUE(c.fluid.solve_steady().converged);
    c.pump.update(c.fluid, 0.0);
  }
  c.fluid.solve_steady();
  const Real q_star = expected_q(0.0);
  const Real q = c.fluid.flow_rate("outlet");
  std::printf("steady darcy: Q = %.6g, expected %.6g, pump %.6g\n", q, q_star, c.pump.flow_rate());
  EXPECT_NEAR(q, q_star, 0.01 * q_star);
  EXPECT_NEAR(c.pump.flow_rate(), q_star, 0.01 * q_star);
  // The pump's pressure rise balances the measured system pressure drop.
  EXPECT_NEAR(c.fluid.pressure_drop("inlet", "outlet"), c.pump.curve().pressure_rise(q_star),
              0.01 * kDp0);
}

// Transient: one update per time step, the way the filter case uses it, with BDF1 and BDF2. The
// fluid's inertia dominates the pressure of each velocity change (rho L dU / dt ~ 100 times
// the system's pressure drop per 1 % change), so this also checks the inertia correction.
// (rho = 1000 as in tests/verification/fluid/test_porous_block.cpp: with rho = 1 the fluid
// solver's pressure drop across the block's sharp edges is itself ~1.5 % low in transient
// steps, a fluid discretisation matter, not the pump's.)
void transient_circuit(Real beta, const std::string& scheme) {
  PumpCurveInletSettings s;
  s.relaxation = 0.5;
  s.initial_flow_rate = 0.3 * kQ0;  // start far from the operating point
  Circuit c(beta, 1000.0, scheme, s);
  const Real dt = 0.05;
  for (int n = 0; n < 60; ++n) {
    c.fluid.step(dt);
    c.pump.update(c.fluid, dt);
  }
  const Real q_star = expected_q(beta);
  const Real q = c.fluid.flow_rate("outlet");
  std::printf("transient %s beta = %g: Q = %.6g, expected %.6g\n", scheme.c_str(), beta, q, q_star);
  EXPECT_NEAR(q, q_star, 0.01 * q_star);
  EXPECT_NEAR(c.pump.flow_rate(), q_star, 0.01 * q_star);
}

TEST(PumpCurveInlet, TransientDarcyCircuitBdf1) {
  transient_circuit(0.0, "bdf1");
}
TEST(PumpCurveInlet, TransientDarcyCircuitBdf2) {
  transient_circuit(0.0, "bdf2");
}
// Nonlinear system dp = a Q + b Q^2: the secant resistance still has the operating point as its
// fixed point.
TEST(PumpCurveInlet, TransientForchheimerCircuit) {
  transient_circuit(2000.0, "bdf1");
}

}  // namespace
}  // namespace frazil::fluid
