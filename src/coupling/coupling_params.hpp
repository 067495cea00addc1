#pragma once
// Parameters of the two-way coupling (method.md §4), plain struct with defaults and units;
// the app fills it from the [coupling] table of the case, the key being the member name.

#include <string_view>

#include "coupling/closures/blended_drag.hpp"
#include "coupling/closures/mixture_viscosity.hpp"
#include "coupling/interpolation.hpp"
#include "coupling/solid_fraction.hpp"

namespace frazil::coupling {

// consistent (default): one blended drag closure (closures/blended_drag.hpp) whose reaction is
// the fluid's only fluid–solid term. paper: Marechal et al. 2014 — mixture viscosity in the
// fluid and in Re_P, Carman–Kozeny/Ergun porous sink (sign corrected) plus the reaction of the
// single-particle drag (method.md §4.5).
enum class CouplingMode { consistent, paper };
CouplingMode coupling_mode_from_name(std::string_view name);  // InputError if unknown
std::string_view coupling_mode_name(CouplingMode mode);
DiluteDrag dilute_drag_from_name(std::string_view name);  // wen_yu | di_felice; InputError
std::string_view dilute_drag_name(DiluteDrag d);

struct CouplingParams {
  CouplingMode mode = CouplingMode::consistent;
  // 2D: closures see alpha_3D = 0.8574 alpha_2D^1.5 (method.md §4.2). The paper mode of the
  // filter case sets it false (the paper does not say; it used alpha_2D). Case key:
  // coupling.closure_solid_fraction = auto (the mode's choice) | area (false) | mapped (true).
  bool map_2d_to_3d = true;
  // Consistent mode: dilute branch of the blended closure, Wen–Yu (default) or Di Felice
  // (closures/blended_drag.hpp); the Ergun branch takes over in the deposit either way.
  DiluteDrag dilute_drag = DiluteDrag::wen_yu;
  // Viscosity of the fluid's viscous term: none (mu_C), paper (eq. 5), krieger_dougherty.
  MixtureViscosityModel fluid_viscosity = MixtureViscosityModel::none;
  Real krieger_dougherty_alpha_max = 0.64;
  // Paper mode: Ergun inertial (Forchheimer) sink on top of the Carman–Kozeny term.
  bool ergun_inertial = true;
  Real sink_constant = 150;  // 150 Ergun, 180 Carman–Kozeny (paper mode)
  Real mean_diameter = 0;    // d_bar of the sink [m]; 0: mean of the particles in the domain
  DepositionParams deposition;
  InterpolationKind interpolation = InterpolationKind::taylor;
  bool substepping = true;  // sub-cycle particles when 2 dt v_max > r_min (§4.8)
  int max_substeps = 16;
  int reorder_interval = 50;  // steps between particle re-sorts by cell (0: never)
  void validate() const;      // InputError naming the field
};

}  // namespace frazil::coupling
