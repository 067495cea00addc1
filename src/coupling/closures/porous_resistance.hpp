#pragma once
// Porous-medium resistance of a particle bed in the superficial velocity U (method.md §4.5,
// references.md §8–9), pure functions, SI units. alpha = solid fraction, eps = 1 - alpha.
//
//   Ergun / Carman–Kozeny viscous term (the paper's eqs. 18–19 with the sign corrected):
//       S_v = -(mu/K) U,  1/K = C alpha^2 / (d^2 (1 - alpha)^3),  C = 150 (Ergun), 180 (C–K)
//   computed directly as 1/K (finite, -> 0 as alpha -> 0; never divides by alpha^2);
//   Ergun inertial (Forchheimer) term:
//       S_i = -beta |U| U,  beta = 1.75 rho alpha / ((1 - alpha)^3 d)      [kg/m^4]
//   so that a uniform bed gives -dp/dx = mu U/K + beta U^2 = Ergun's equation (Ergun 1952).

#include "core/error.hpp"
#include "core/types.hpp"

namespace frazil::coupling {

inline constexpr Real kErgunViscous = 150.0;
inline constexpr Real kCarmanKozeny = 180.0;
inline constexpr Real kErgunInertial = 1.75;

// 1/K [1/m^2]. Requires 0 <= alpha < 1, d > 0.
inline Real inverse_permeability(Real alpha, Real d, Real constant = kErgunViscous) {
  FRAZIL_ASSERT(alpha >= 0 && alpha < 1 && d > 0);
  const Real eps = 1 - alpha;
  return constant * alpha * alpha / (d * d * eps * eps * eps);
}

// K [m^2] for alpha > 0 (reporting only; the solver uses 1/K).
inline Real permeability(Real alpha, Real d, Real constant = kErgunViscous) {
  return 1 / inverse_permeability(alpha, d, constant);
}

// Forchheimer coefficient beta [kg/m^4] of the Ergun inertial term.
inline Real forchheimer_coefficient(Real alpha, Real d, Real rho) {
  FRAZIL_ASSERT(alpha >= 0 && alpha < 1 && d > 0);
  const Real eps = 1 - alpha;
  return kErgunInertial * rho * alpha / (eps * eps * eps * d);
}

// Ergun's pressure gradient -dp/dx [Pa/m] of a uniform bed at superficial speed U.
inline Real ergun_pressure_gradient(Real alpha, Real d, Real mu, Real rho, Real U) {
  return mu * U * inverse_permeability(alpha, d) + forchheimer_coefficient(alpha, d, rho) * U * U;
}

}  // namespace frazil::coupling
