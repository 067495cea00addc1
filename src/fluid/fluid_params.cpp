#include "fluid/fluid_params.hpp"

#include <numbers>
#include <string>

#include "core/error.hpp"

namespace frazil::fluid {
namespace {

void require(bool ok, const std::string& key, Real value, const std::string& range) {
  if (!ok) {
    throw InputError("fluid." + key + " = " + std::to_string(value) + " is outside " + range);
  }
}

}  // namespace

void validate(const FluidParams& p) {
  require(p.density > 0.0, "density", p.density, "(0, inf) kg/m^3");
  require(p.viscosity > 0.0, "viscosity", p.viscosity, "(0, inf) Pa s");
  require(p.order >= 1 && p.order <= 3, "order", p.order, "{1, 2, 3}");
  require(p.central_blending >= 0.0 && p.central_blending <= 1.0, "central_blending",
          p.central_blending, "[0, 1]");
  require(p.relax_velocity > 0.0 && p.relax_velocity <= 1.0, "relax_velocity", p.relax_velocity,
          "(0, 1]");
  require(p.relax_pressure >= 0.0 && p.relax_pressure <= 1.0, "relax_pressure", p.relax_pressure,
          "(0, 1] (or 0: the algorithm's default)");
  require(p.max_outer_iterations >= 1, "max_outer_iterations", p.max_outer_iterations, "[1, inf)");
  require(p.max_steady_iterations >= 1, "max_steady_iterations", p.max_steady_iterations,
          "[1, inf)");
  require(p.outer_tolerance > 0.0, "outer_tolerance", p.outer_tolerance, "(0, inf)");
  require(p.piso_correctors >= 1, "piso_correctors", p.piso_correctors, "[1, inf)");
  require(p.non_orthogonal_correctors >= -1, "non_orthogonal_correctors",
          p.non_orthogonal_correctors, "[0, inf) (or -1: auto)");
  require(p.divergence_factor > 1.0, "divergence_factor", p.divergence_factor, "(1, inf)");
  require(p.divergence_speed_factor > 1.0, "divergence_speed_factor", p.divergence_speed_factor,
          "(1, inf)");
  if (p.algorithm != "simple" && p.algorithm != "simplec" && p.algorithm != "piso") {
    throw InputError("fluid.algorithm = '" + p.algorithm + "' (valid: simple, simplec, piso)");
  }
  if (p.time_scheme != "bdf1" && p.time_scheme != "bdf2") {
    throw InputError("fluid.time_scheme = '" + p.time_scheme + "' (valid: bdf1, bdf2)");
  }
  if (p.cell_velocity_from_fluxes && (p.order != 1 || p.algorithm == "simplec")) {
    throw InputError("fluid.cell_velocity_from_fluxes needs fluid.order = 1 (not " +
                     std::to_string(p.order) + ") and algorithm simple or piso (not '" +
                     p.algorithm + "')");
  }
  if (p.porous_viscosity != "fluid" && p.porous_viscosity != "mixture") {
    throw InputError("fluid.porous_viscosity = '" + p.porous_viscosity +
                     "' (valid: fluid, mixture)");
  }
}

int effective_non_orthogonal_correctors(const FluidParams& p, Real max_non_orthogonality) {
  if (p.non_orthogonal_correctors >= 0) return p.non_orthogonal_correctors;
  const Real threshold = kAutoNonOrthogonalThresholdDeg * std::numbers::pi / 180.0;
  return max_non_orthogonality > threshold ? 1 : 0;
}

Real effective_relax_pressure(const FluidParams& p) {
  if (p.relax_pressure > 0.0) return p.relax_pressure;
  return p.algorithm == "simplec" ? 1.0 : 0.3;
}

}  // namespace frazil::fluid
