// Single sphere settling in quiescent fluid (references.md §6): terminal velocity against
// Stokes (Re << 1) and the Schiller-Naumann root at Re ~ 10 (d = 822.9 um ice in fuel),
// computed here by bisection on 24 Re (1 + 0.15 Re^0.687) = (4/3) Ar, with the exponential
// integrator at dt = 1 ms and dt = 10 tau_p (tau_p = rho_P d^2 / (18 mu)); tolerance 0.5 %.
// The explicit (paper) scheme's error against dt, with and without the C_D cap, is printed
// (docs/validation/particles.md) and its stability limit dt < 2 tau_p is checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "particles/analytic_fluid.hpp"
#include "particles/particle_system.hpp"

namespace fp = frazil::particles;
using frazil::Real;
using frazil::Vec3;

namespace {
constexpr Real kRhoF = 850, kRhoP = 917, kMu = 1e-3, kG = 9.81;

Real bisect(const std::function<Real(Real)>& f, Real lo, Real hi) {
  for (int k = 0; k < 200; ++k) {
    const Real mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}
// Terminal velocity from C_D(Re) Re^2 = (4/3) Ar with f(Re) = C_D Re / 24.
Real terminal_velocity(Real d, const std::function<Real(Real)>& f) {
  const Real ar = kRhoF * (kRhoP - kRhoF) * kG * d * d * d / (kMu * kMu);
  const Real re = bisect([&](Real r) { return 24 * r * f(r) - 4.0 / 3.0 * ar; }, 1e-12, 1e4);
  return re * kMu / (kRhoF * d);
}
Real sn_f(Real re) {
  return 1 + 0.15 * std::pow(re, 0.687);
}
Real paper_f(Real re) {
  return 1 + std::pow(re, 0.75) / 10;
}

struct Settle {
  Real velocity;  // |v| at the end
  bool diverged;
};
Settle settle(Real d, Real dt, Real t_end, fp::DragLaw law, fp::Integrator integ, bool cap) {
  fp::ParticleSystemConfig c;
  c.drag = law;
  c.integrator = integ;
  c.paper_cd_cap = cap;
  fp::ParticleSystem sys(c);
  sys.store().add_with_density(Vec3::Zero(), Vec3::Zero(), d / 2, kRhoP);
  fp::AnalyticFluidParams fpar;
  fpar.density = kRhoF;
  fpar.viscosity = kMu;
  const fp::AnalyticFluid fluid(fpar);
  const int steps = static_cast<int>(std::ceil(t_end / dt));
  for (int k = 0; k < steps; ++k) {
    sys.step(fluid, dt);
    if (!std::isfinite(sys.store().velocity()[0].norm()) || sys.store().velocity()[0].norm() > 10)
      return {sys.store().velocity()[0].norm(), true};
  }
  return {sys.store().velocity()[0].norm(), false};
}
Real tau_p(Real d) {
  return kRhoP * d * d / (18 * kMu);
}
}  // namespace

TEST(Settling, SchillerNaumannRootMatchesReferenceValue) {
  // Cross-check of this test's own root against references.md §6 (14.30 mm/s, Re = 10.0).
  const Real d = 822.9e-6;
  const Real u = terminal_velocity(d, sn_f);
  EXPECT_NEAR(u, 14.30e-3, 0.01e-3);
  EXPECT_NEAR(kRhoF * u * d / kMu, 10.0, 0.05);
  EXPECT_NEAR(tau_p(d), 34.5e-3, 0.1e-3);
}

TEST(Settling, StokesExponentialIntegrator) {
  const Real d = 20e-6;  // Re ~ 2.5e-4: SN differs from Stokes by 0.05 %
  const Real u_stokes = (kRhoP - kRhoF) * kG * d * d / (18 * kMu);
  for (Real dt : {1e-3, 10 * tau_p(d)}) {
    const Settle s = settle(d, dt, 200 * tau_p(d) + 50 * dt, fp::DragLaw::schiller_naumann,
                            fp::Integrator::exponential, false);
    EXPECT_NEAR(s.velocity / u_stokes, 1, 5e-3) << "dt = " << dt;
  }
}

TEST(Settling, SchillerNaumannAtRe10ExponentialIntegrator) {
  const Real d = 822.9e-6;
  const Real u_sn = terminal_velocity(d, sn_f);
  for (Real dt : {1e-3, 10 * tau_p(d)}) {
    const Settle s = settle(d, dt, 60 * tau_p(d) + 30 * dt, fp::DragLaw::schiller_naumann,
                            fp::Integrator::exponential, false);
    EXPECT_FALSE(s.diverged);
    EXPECT_NEAR(s.velocity / u_sn, 1, 5e-3) << "dt = " << dt;
  }
}

TEST(Settling, AddedMassSlowsTransientNotTerminalVelocity) {
  // Stokes regime: v(t) = U (1 - exp(-t/tau)), tau = m_eff/(3 pi mu d); with added mass
  // m_eff = (rho_P + C_A rho_C) V (method.md §3.1): 46 % slower transient, same U.
  const Real d = 20e-6, u_stokes = (kRhoP - kRhoF) * kG * d * d / (18 * kMu);
  for (Real ca : {0.0, 0.5}) {
    fp::ParticleSystemConfig c;
    c.added_mass_coefficient = ca;
    fp::ParticleSystem sys(c);
    sys.store().add_with_density(Vec3::Zero(), Vec3::Zero(), d / 2, kRhoP);
    fp::AnalyticFluidParams fpar;
    const fp::AnalyticFluid fluid(fpar);
    const Real tau = (kRhoP + ca * kRhoF) * d * d / (18 * kMu);
    const Real dt = tau / 20;
    for (int k = 0; k < 20; ++k) sys.step(fluid, dt);  // t = tau
    const Real v = -sys.store().velocity()[0].y();
    EXPECT_NEAR(v / (u_stokes * (1 - std::exp(-1.0))), 1, 2e-3) << "C_A = " << ca;
    for (int k = 0; k < 400; ++k) sys.step(fluid, dt);
    EXPECT_NEAR(-sys.store().velocity()[0].y() / u_stokes, 1, 2e-3) << "C_A = " << ca;
  }
}

TEST(Settling, ExplicitSchemeErrorTable) {
  // Paper law (eq. 7) and its terminal velocity; d = 400 um ice (tau_p = 8.15 ms).
  const Real d = 400e-6, tau = tau_p(d);
  const Real u_ref = terminal_velocity(d, paper_f);
  std::printf(
      "explicit (paper eq. 2 + eq. 7 drag), d = 400 um, tau_p = %.3g ms, U_ref = %.4g mm/s\n",
      1e3 * tau, 1e3 * u_ref);
  std::printf("| dt/tau_p | dt (ms) | error no cap | error with cap | exponential |\n");
  std::printf("|---|---|---|---|---|\n");
  for (Real ratio : {0.05, 0.2, 0.5, 1.0, 1.5, 1.9, 2.5, 5.0, 10.0}) {
    const Real dt = ratio * tau;
    const Real t_end = 80 * tau + 40 * dt;
    const Settle free =
        settle(d, dt, t_end, fp::DragLaw::paper, fp::Integrator::explicit_euler, false);
    const Settle capped =
        settle(d, dt, t_end, fp::DragLaw::paper, fp::Integrator::explicit_euler, true);
    const Settle expo =
        settle(d, dt, t_end, fp::DragLaw::paper, fp::Integrator::exponential, false);
    char a[32], b[32];
    if (free.diverged)
      std::snprintf(a, sizeof a, "diverges");
    else
      std::snprintf(a, sizeof a, "%+.2f %%", 100 * (free.velocity / u_ref - 1));
    if (capped.diverged)
      std::snprintf(b, sizeof b, "diverges");
    else
      std::snprintf(b, sizeof b, "%+.2f %%", 100 * (capped.velocity / u_ref - 1));
    std::printf("| %.2f | %.3g | %s | %s | %+.3f %% |\n", ratio, 1e3 * dt, a, b,
                100 * (expo.velocity / u_ref - 1));
    // Stable explicit steps reach the exact terminal velocity (the steady state of the
    // scheme is the force balance); beyond dt = 2 tau_p the uncapped scheme diverges.
    if (ratio < 1.9) {
      EXPECT_NEAR(free.velocity / u_ref, 1, 5e-3) << ratio;
    }
    if (ratio > 2.0) {
      EXPECT_TRUE(free.diverged) << ratio;
    }
    EXPECT_FALSE(capped.diverged) << ratio;
    EXPECT_NEAR(expo.velocity / u_ref, 1, 5e-3) << ratio;
  }
}
