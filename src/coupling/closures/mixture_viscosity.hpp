#pragma once
// Mixture (suspension) viscosity closures (method.md §4.6), pure functions, SI units.
//
//   paper (Marechal et al. 2014, eq. 5; Clift, Grace & Weber 1978):
//       mu_M = mu_C (1 - alpha)^(-2.5)
//   krieger_dougherty (Krieger & Dougherty 1959), the usual dense-suspension alternative:
//       mu_M = mu_C (1 - alpha/alpha_max)^(-[eta] alpha_max),  [eta] = 2.5 (Einstein)
//
// alpha is the solid (envelope) volume fraction the closure is calibrated on (3D volume
// fraction; in 2D the caller maps the area fraction first, closures/solid_fraction_mapping.hpp).
// Both need alpha below their singularity (1, resp. alpha_max): the solid fraction is capped
// upstream (solid_fraction.hpp), so here an out-of-range alpha is an internal error.

#include <cmath>

#include "core/error.hpp"
#include "core/types.hpp"

namespace frazil::coupling {

enum class MixtureViscosityModel { none, paper, krieger_dougherty };

// Eq. (5) of the paper. Requires 0 <= alpha < 1.
inline Real mixture_viscosity_paper(Real mu_c, Real alpha) {
  FRAZIL_ASSERT(alpha >= 0 && alpha < 1);
  return mu_c * std::pow(1 - alpha, -2.5);
}

// Krieger–Dougherty. Requires 0 <= alpha < alpha_max <= 1.
inline Real mixture_viscosity_krieger_dougherty(Real mu_c, Real alpha, Real alpha_max,
                                                Real intrinsic = 2.5) {
  FRAZIL_ASSERT(alpha >= 0 && alpha < alpha_max);
  return mu_c * std::pow(1 - alpha / alpha_max, -intrinsic * alpha_max);
}

inline Real mixture_viscosity(MixtureViscosityModel model, Real mu_c, Real alpha, Real alpha_max) {
  switch (model) {
    case MixtureViscosityModel::none:
      return mu_c;
    case MixtureViscosityModel::paper:
      return mixture_viscosity_paper(mu_c, alpha);
    case MixtureViscosityModel::krieger_dougherty:
      return mixture_viscosity_krieger_dougherty(mu_c, alpha, alpha_max);
  }
  return mu_c;
}

}  // namespace frazil::coupling
