#pragma once
// 2D area fraction -> 3D volume fraction for the closures only (method.md §4.2).
//
// A 2D particle is a disk for geometry, so the 2D solid fraction is an area fraction; the
// closures (Ergun/Carman–Kozeny, mixture viscosity, Di Felice, Wen–Yu) are calibrated on 3D
// volume fractions. Conversion attributed to Hoomans, Kuipers, Briels & van Swaaij (1996):
//     alpha_3D = (2 / sqrt(pi sqrt(3))) alpha_2D^(3/2) = 0.8574 alpha_2D^(3/2)
// (hexagonal packing 0.9069 -> 0.7405 = FCC; 0.82 -> 0.637; 0.84 -> 0.660).
// Contacts and conservation keep the area fraction.

#include <cmath>

#include "core/types.hpp"

namespace frazil::coupling {

inline const Real kHoomansFactor = 2.0 / std::sqrt(3.14159265358979323846 * std::sqrt(3.0));

inline Real alpha_3d_from_2d(Real alpha_2d) {
  return kHoomansFactor * alpha_2d * std::sqrt(alpha_2d);
}

// The solid fraction a closure sees: mapped in 2D when `map_2d_to_3d`, unchanged in 3D.
inline Real closure_solid_fraction(Real alpha, int dim, bool map_2d_to_3d) {
  return (dim == 2 && map_2d_to_3d) ? alpha_3d_from_2d(alpha) : alpha;
}

}  // namespace frazil::coupling
