#pragma once
// Drag law `schiller_naumann`: Schiller & Naumann (1933), method.md §3.2,
//   C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above,  Re = rho_C d |u - v| / mu_C,
// returned as k = 3 pi mu_C d f, f = C_D Re/24, so that F_D = k (u - v).

#include <cmath>

#include "particles/forces/drag_input.hpp"

namespace frazil::particles {

inline Real drag_schiller_naumann(const DragInput& in) {
  const Real re = in.rho_fluid * in.diameter * in.slip / in.mu_fluid;
  const Real f = re < 1000 ? 1 + 0.15 * std::pow(re, 0.687) : 0.44 * re / 24;
  return 3 * kPi * in.mu_fluid * in.diameter * f;
}

}  // namespace frazil::particles
