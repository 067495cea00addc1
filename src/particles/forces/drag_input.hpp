#pragma once
// Common input of the drag laws. Each law returns the linear drag coefficient k (kg/s) such
// that F_D = k (u - v): the form both integrators use (method.md §3.1).

#include "core/types.hpp"

namespace frazil::particles {

inline constexpr Real kPi = 3.14159265358979323846;

struct DragInput {
  Real diameter = 0;        // d, m
  Real slip = 0;            // |u - v|, m/s
  Real rho_fluid = 0;       // rho_C, kg/m^3
  Real mu_fluid = 0;        // mu_C, Pa s
  Real solid_fraction = 0;  // alpha
  Real k_cap = 0;           // upper bound on k (kg/s); <= 0: no cap (paper law only)
};

}  // namespace frazil::particles
