#pragma once
// Integrator `explicit`: the paper's eq. (2) as a forward-Euler velocity step with Maury's
// end-of-step convention (method.md §3.4): v^ = v^n + dt (k (u - v^n) + F_other)/m,
// then (after the projection) X^(n+1) = X^n + dt v^(n+1). Stable only for dt < 2 tau_p
// (tau_p = m/k) unless the paper's C_D cap (k <= m/dt) is on. Contact mass m~ = m.

#include "particles/integrators/a_priori.hpp"

namespace frazil::particles {

inline APrioriOutput explicit_step(const APrioriInput& in) {
  APrioriOutput out;
  const Vec3 f_drag = in.k * (in.u - in.v);
  out.v_hat = in.v + in.dt / in.m_eff * (f_drag + in.f_other);
  out.drag_impulse = in.dt * f_drag;
  out.m_contact = in.m_eff;
  return out;
}

}  // namespace frazil::particles
