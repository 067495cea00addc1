#pragma once
// Drag law `di_felice`: Di Felice (1994) hindered drag, method.md §3.2, eps = 1 - alpha,
//   F_D = F_D0 eps^(-chi),  F_D0 = 1/2 C_D0 rho_C (pi d^2/4) eps^2 |u - v| (u - v),
//   C_D0 = (0.63 + 4.8/sqrt(Re_eps))^2,  Re_eps = rho_C eps |u - v| d / mu_C,
//   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_eps)^2 / 2).
// u is the interstitial fluid velocity (the FluidProvider's business). Rewritten without
// the 1/Re singularity: k = (S/2) eps^(1 - chi) (0.63 sqrt(Re) + 4.8)^2 mu_C / d.

#include <cmath>

#include "particles/forces/drag_input.hpp"

namespace frazil::particles {

inline Real drag_di_felice(const DragInput& in) {
  const Real eps = 1 - in.solid_fraction;
  const Real re = in.rho_fluid * eps * in.slip * in.diameter / in.mu_fluid;
  const Real lg = re > 0 ? std::log10(re) : -300.0;
  const Real chi = 3.7 - 0.65 * std::exp(-(1.5 - lg) * (1.5 - lg) / 2);
  const Real s = kPi * in.diameter * in.diameter / 4;
  const Real c = 0.63 * std::sqrt(re) + 4.8;
  return 0.5 * s * std::pow(eps, 1 - chi) * c * c * in.mu_fluid / in.diameter;
}

}  // namespace frazil::particles
