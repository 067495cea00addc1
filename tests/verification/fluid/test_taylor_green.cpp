// Decaying Taylor–Green vortex (references.md §3) on [0, pi]^2 with the exact, time-dependent
// velocity on the boundary; transient SIMPLE with converged outer iterations, BDF2 started from
// the exact solution at t = -dt. Temporal order from successive differences of the solutions
// at t_end for dt, dt/2, dt/4, dt/8 on a fixed mesh (spatial error cancels): gate >= 1.8.
//
// History: these tests failed (successive differences ~2.5e-4 for every halving, BDF1 and
// BDF2 alike) because the Rhie–Chow face flux interpolated V/a~ and (rho V/dt)/a~ as ratios:
// the converged face flux then carried an O(h^2) defect that depended on dt, i.e. a
// first-order-in-dt error whatever the time scheme. The steady state reached by time stepping
// (the same vortex with frozen boundary values, run to t = 50) differed by ~1e-3 between two dt.
// rhie_chow.hpp now interpolates the coefficients, so that defect is independent of alpha and
// dt; SteadyStateIndependentOfDt below guards it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {
namespace {

constexpr double kNu = 0.05;

Vec3 tg_velocity(const Vec3& x, double t) {
  const double f = std::exp(-2.0 * kNu * t);
  return {-std::cos(x.x()) * std::sin(x.y()) * f, std::sin(x.x()) * std::cos(x.y()) * f, 0.0};
}

// frozen: boundary values of t = 0 for all t (the flow then tends to a steady state).
std::vector<double> run_tg(const mesh::Mesh& m, const std::string& scheme, int steps, double t_end,
                           bool frozen = false, double alpha_u = 0.9, double alpha_p = 0.5) {
  FluidParams prm;
  prm.density = 1.0;
  prm.viscosity = kNu;
  prm.time_scheme = scheme;
  prm.relax_velocity = alpha_u;
  prm.relax_pressure = alpha_p;
  prm.max_outer_iterations = 200;
  prm.outer_tolerance = 1e-10;
  prm.momentum_solver.rel_tolerance = 1e-10;
  prm.pressure_solver.rel_tolerance = 1e-8;
  BoundaryConditions bcs(m);
  const PatchBc exact =
      frozen ? PatchBc::velocity_inlet([](const Vec3& x, double) { return tg_velocity(x, 0.0); })
             : PatchBc::velocity_inlet(tg_velocity);
  for (const char* p : {"inlet", "outlet", "bottom", "top"}) bcs.set(p, exact);
  FluidSolver s(m, prm, bcs);
  const double dt = t_end / steps;
  s.set_initial_condition(
      [](const Vec3& x) { return tg_velocity(x, 0.0); },
      [](const Vec3& x) { return -0.25 * (std::cos(2 * x.x()) + std::cos(2 * x.y())); });
  s.set_previous_level([dt](const Vec3& x) { return tg_velocity(x, -dt); }, dt);
  for (int k = 0; k < steps; ++k) {
    const StepReport r = s.step(dt);
    EXPECT_TRUE(r.converged) << "step " << k << " residual " << r.last().max_residual(2);
  }
  std::vector<double> out(s.velocity()[0]);
  out.insert(out.end(), s.velocity()[1].begin(), s.velocity()[1].end());
  return out;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

TEST(TaylorGreen, Bdf2TemporalOrder) {
  const double pi = std::numbers::pi;
  const mesh::Mesh m = mesh::make_channel_2d({pi, pi, 16, 16, 1.0, false, std::nullopt});
  const double t_end = 2.0;
  std::vector<std::vector<double>> sol;
  for (const int steps : {4, 8, 16, 32}) sol.push_back(run_tg(m, "bdf2", steps, t_end));
  const double d1 = rms_difference(sol[0], sol[1]), d2 = rms_difference(sol[1], sol[2]),
               d3 = rms_difference(sol[2], sol[3]);
  const double o1 = std::log2(d1 / d2), o2 = std::log2(d2 / d3);
  std::printf("taylor-green bdf2: differences %.3e %.3e %.3e, orders %.2f %.2f\n", d1, d2, d3, o1,
              o2);
  EXPECT_GE(o2, 1.8);
}

TEST(TaylorGreen, Bdf1IsFirstOrder) {
  const double pi = std::numbers::pi;
  const mesh::Mesh m = mesh::make_channel_2d({pi, pi, 12, 12, 1.0, false, std::nullopt});
  std::vector<std::vector<double>> sol;
  for (const int steps : {4, 8, 16}) sol.push_back(run_tg(m, "bdf1", steps, 2.0));
  const double o = std::log2(rms_difference(sol[0], sol[1]) / rms_difference(sol[1], sol[2]));
  std::printf("taylor-green bdf1 order %.2f\n", o);
  EXPECT_NEAR(o, 1.0, 0.2);
}

// method.md §2.3: the converged Rhie–Chow flux must not depend on dt. With the boundary values
// frozen at t = 0 the flow settles to a steady state (viscous time ~ 1/(2 nu) = 10, run to
// t = 100); the end states for dt = 100/32 and 100/64 and the steady SIMPLE solution must agree
// to solver tolerance (before the fix: 1.7e-4 between the two dt and 5.7e-4 from steady, first
// order in dt).
TEST(TaylorGreen, SteadyStateIndependentOfDt) {
  const double pi = std::numbers::pi;
  const mesh::Mesh m = mesh::make_channel_2d({pi, pi, 12, 12, 1.0, false, std::nullopt});
  const std::vector<double> a = run_tg(m, "bdf2", 32, 100.0, true, 0.7, 0.3);
  const std::vector<double> b = run_tg(m, "bdf1", 64, 100.0, true, 0.6, 0.4);
  FluidParams prm;
  prm.density = 1.0;
  prm.viscosity = kNu;
  prm.outer_tolerance = 1e-11;
  prm.momentum_solver.rel_tolerance = 1e-10;
  prm.pressure_solver.rel_tolerance = 1e-10;
  BoundaryConditions bcs(m);
  const PatchBc frozen =
      PatchBc::velocity_inlet([](const Vec3& x, double) { return tg_velocity(x, 0.0); });
  for (const char* p : {"inlet", "outlet", "bottom", "top"}) bcs.set(p, frozen);
  FluidSolver s(m, prm, bcs);
  EXPECT_TRUE(s.solve_steady().converged);
  std::vector<double> c(s.velocity()[0]);
  c.insert(c.end(), s.velocity()[1].begin(), s.velocity()[1].end());
  const double dab = rms_difference(a, b), dac = rms_difference(a, c);
  std::printf("taylor-green frozen: |u(dt) - u(dt/2)| %.2e, |u(dt) - u_steady| %.2e\n", dab, dac);
  EXPECT_LT(dab, 1e-8);
  EXPECT_LT(dac, 1e-8);
}

}  // namespace
}  // namespace frazil::fluid
