#pragma once
// Drag law `paper`: Marechal et al. 2014, eqs. (4)-(7) (method.md §3.1).
//   F_D = -(C_D/2) rho_C S_P |V_R| V_R,  S_P = pi d^2/4                  (eq. 4)
//   mu_M = mu_C (1 - alpha)^(-2.5)                                        (eq. 5)
//   Re_P = rho_C d |V_R| / mu_M                                           (eq. 6)
//   C_D = 24/Re (1 + Re^0.75/10) for Re < 1000, 0.44 above                (eq. 7)
// and the paper's cap C_D <= C_D,max "related to the time step": we take the bound that
// keeps the explicit step from overshooting the fluid velocity, k = C_D rho S |V_R|/2 <=
// m/dt (the caller passes k_cap = m_eff/dt, or 0 for no cap). Written as
// k = 3 pi mu_M d f with f = C_D Re/24 (finite at Re -> 0).

#include <algorithm>
#include <cmath>

#include "particles/forces/drag_input.hpp"

namespace frazil::particles {

inline Real mixture_viscosity(Real mu_c, Real alpha) {
  return mu_c * std::pow(1 - alpha, -2.5);
}

inline Real drag_paper(const DragInput& in) {
  const Real mu_m = mixture_viscosity(in.mu_fluid, in.solid_fraction);
  const Real re = in.rho_fluid * in.diameter * in.slip / mu_m;
  const Real f = re < 1000 ? 1 + std::pow(re, 0.75) / 10 : 0.44 * re / 24;
  const Real k = 3 * kPi * mu_m * in.diameter * f;
  return in.k_cap > 0 ? std::min(k, in.k_cap) : k;
}

}  // namespace frazil::particles
