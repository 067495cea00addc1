// A priori step: the exponential integrator is exact for dv/dt = (u - v)/tau + a with
// constant tau (method.md §3.1), its drag impulse and effective contact mass limits, and the
// explicit step's formula.
#include <gtest/gtest.h>

#include <cmath>

#include "particles/integrators/explicit_step.hpp"
#include "particles/integrators/exponential_step.hpp"

namespace fp = frazil::particles;
using frazil::Real;
using frazil::Vec3;

namespace {
fp::APrioriInput make(Real dt, Real tau) {
  fp::APrioriInput in;
  in.v = Vec3(0.01, -0.02, 0.003);
  in.u = Vec3(0.05, 0.0, -0.01);
  in.m_eff = 2e-7;
  in.k = in.m_eff / tau;
  in.f_other = Vec3(0, -9.81 * 0.07 * in.m_eff, 0);
  in.dt = dt;
  return in;
}
}  // namespace

TEST(ExponentialStep, ExactSolutionOfLinearRelaxation) {
  for (Real ratio : {1e-3, 0.1, 1.0, 10.0, 300.0}) {
    const Real tau = 5e-3, dt = ratio * tau;
    const auto in = make(dt, tau);
    const auto out = fp::exponential_step(in);
    const Vec3 a = in.f_other / in.m_eff;
    const Vec3 vt = in.u + tau * a;
    const Vec3 exact = vt + (in.v - vt) * std::exp(-dt / tau);
    EXPECT_LT((out.v_hat - exact).norm(), 1e-14 * (1 + vt.norm())) << ratio;
    // Impulse: m dv = J_D + dt F_other.
    const Vec3 balance = in.m_eff * (out.v_hat - in.v) - out.drag_impulse - dt * in.f_other;
    EXPECT_LT(balance.norm(), 1e-14 * in.m_eff * (1 + vt.norm())) << ratio;
  }
}

TEST(ExponentialStep, EffectiveContactMassLimits) {
  const Real tau = 5e-3;
  // tau >> dt: m~ -> m_eff; tau << dt: m~ -> k dt.
  const auto slow = fp::exponential_step(make(1e-8, tau));
  EXPECT_NEAR(slow.m_contact / 2e-7, 1 + 0.5 * 1e-8 / tau, 1e-12);  // x/(1 - e^-x) = 1 + x/2 + ...
  const auto fast = fp::exponential_step(make(100 * tau, tau));
  EXPECT_NEAR(fast.m_contact / (2e-7 / tau * 100 * tau), 1, 1e-12);
  // A contact impulse P changes v by P/m~: check with a constant extra force P/dt.
  const Real dt = 2 * tau;
  auto in = make(dt, tau);
  const auto base = fp::exponential_step(in);
  const Vec3 p(0, 1e-9, 0);
  in.f_other += p / dt;
  const auto pushed = fp::exponential_step(in);
  EXPECT_LT(((pushed.v_hat - base.v_hat) - p / base.m_contact).norm(),
            1e-12 * p.norm() / base.m_contact);
}

TEST(ExponentialStep, NoDragIsFreeFlight) {
  auto in = make(1e-3, 1.0);
  in.k = 0;
  const auto out = fp::exponential_step(in);
  EXPECT_LT((out.v_hat - (in.v + in.dt * in.f_other / in.m_eff)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(out.m_contact, in.m_eff);
}

TEST(ExplicitStep, ForwardEuler) {
  const auto in = make(1e-3, 5e-3);
  const auto out = fp::explicit_step(in);
  const Vec3 expected = in.v + in.dt / in.m_eff * (in.k * (in.u - in.v) + in.f_other);
  EXPECT_LT((out.v_hat - expected).norm(), 1e-16);
  EXPECT_DOUBLE_EQ(out.m_contact, in.m_eff);
}
