#pragma once
// Integrator `exponential` (method.md §3.1, default): drag linearised as F_D = k (u - v)
// over the step (k from v^n), a = F_other/m_eff constant, tau = m_eff/k:
//   v^  = u + tau a + (v^n - u - tau a) e^(-dt/tau)
//   J_D = m_eff [ (1 - e^(-dt/tau)) (u + tau a - v^n) - a dt ]
//   m~  = m_eff (dt/tau) / (1 - e^(-dt/tau))
// exact for constant u, a, tau; stable and non-overshooting for any dt/tau; -> the explicit
// step as dt/tau -> 0. Uses expm1 so that small dt/tau loses no digits.

#include <cmath>

#include "particles/integrators/a_priori.hpp"

namespace frazil::particles {

inline APrioriOutput exponential_step(const APrioriInput& in) {
  APrioriOutput out;
  const Vec3 a = in.f_other / in.m_eff;
  const Real x = in.k * in.dt / in.m_eff;  // dt / tau
  if (x < 1e-12) {                         // no drag: free fall
    out.v_hat = in.v + in.dt * a;
    out.drag_impulse = in.dt * in.k * (in.u - in.v);
    out.m_contact = in.m_eff;
    return out;
  }
  const Real tau = in.m_eff / in.k;
  const Real one_minus_e = -std::expm1(-x);  // 1 - e^(-x)
  const Vec3 target = in.u + tau * a;        // terminal velocity in the local flow
  out.v_hat = in.v + one_minus_e * (target - in.v);
  out.drag_impulse = in.m_eff * (one_minus_e * (target - in.v) - in.dt * a);
  out.m_contact = in.m_eff * x / one_minus_e;
  return out;
}

}  // namespace frazil::particles
