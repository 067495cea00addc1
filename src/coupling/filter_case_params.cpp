// The parameters of the filter case (filter_case.hpp): the paper's defaults, the short case of
// the regression tests, the two coupling modes, and the checks of a case.

#include "coupling/filter_case.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "coupling/coupling_modes.hpp"

namespace frazil::coupling {

fluid::FluidParams FilterCaseParams::default_fluid() {
  fluid::FluidParams f;
  f.density = 850;
  f.viscosity = 1e-3;
  f.algorithm = "simple";
  f.time_scheme = "bdf1";
  f.relax_velocity = 0.8;
  f.relax_pressure = 0.3;
  f.max_outer_iterations = 20;
  f.outer_tolerance = 1e-5;
  return f;
}

InjectionParams FilterCaseParams::default_injection() {
  InjectionParams p;  // 10 000 ppm ice, 917 kg/m^3, porosity 0.5, U[150, 250] um
  p.patch = "inlet";  // the channel's inlet, x = 0
  p.depth = 1e-3;     // particles start r + U(0, 1 mm) downstream of it
  return p;
}

particles::ParticleSystemConfig FilterCaseParams::default_particles() {
  particles::ParticleSystemConfig c;
  c.dim = 2;
  c.gravity = Vec3(0, -9.81, 0);
  c.drag = particles::DragLaw::schiller_naumann;  // consistent mode hands k_p through it
  c.buoyancy = particles::BuoyancyModel::archimedes;
  c.added_mass_coefficient = kSphereAddedMass;
  c.solver = particles::contact::SolverKind::apgd;
  c.tolerance_relative = 1e-3;
  return c;
}

void FilterCaseParams::use_short_case() {
  length = 0.02;
  height = 0.01;
  filter_x = 0.01;
  nx = 20;
  ny = 10;
  injection.concentration_ppm = 50000;
  steps = 400;
  snapshot_times = {};
}

void FilterCaseParams::use_paper_mode() {
  coupling::use_paper_mode(coupling, fluid, particles);
}

void FilterCaseParams::use_consistent_mode() {
  coupling::use_consistent_mode(coupling, fluid, particles);
}

void FilterCaseParams::validate() const {
  auto fail = [](const std::string& m) { throw InputError("filter case: " + m); };
  if (!(length > 0 && height > 0)) fail("length and height must be > 0");
  if (!(filter_x > 0 && filter_x < length)) fail("filter_x must be inside (0, length)");
  if (nx < 2 || ny < 1) fail("nx must be >= 2 and ny >= 1");
  if (!(inlet_velocity > 0)) fail("inlet_velocity must be > 0");
  if (pump_curve) {
    if (!(pump_relaxation > 0 && pump_relaxation <= 1)) fail("pump_relaxation must be in (0, 1]");
    if (inlet_velocity * height > pump_curve->max_flow_rate() * (1 + 1e-9))
      fail("the initial inlet flow rate inlet_velocity * height = " +
           std::to_string(inlet_velocity * height) + " m^2/s exceeds the pump's free delivery " +
           std::to_string(pump_curve->max_flow_rate()) + " m^2/s");
  }
  if (!(dt > 0)) fail("dt must be > 0");
  if (steps < 1) fail("steps must be >= 1");
  if (particles.dim != 2) fail("particles.dim must be 2 (the case is 2D)");
  const Real cell = std::min(length / nx, height / ny);
  if (2 * injection.r_max >= cell)
    fail("cells must be larger than the particles (paper): min cell size " + std::to_string(cell) +
         " m <= particle diameter " + std::to_string(2 * injection.r_max) + " m");
  coupling.validate();
  injection.validate();
  fluid::validate(fluid);
  if (filter_medium) {
    fluid::validate(*filter_medium, "filter.medium_");
    if (fluid.order != 1)
      fail("the filter medium resistance (porous jump) needs fluid.order = 1, not " +
           std::to_string(fluid.order));
  }
  particles.validate();
  stall_limits().validate();
}

StallLimits FilterCaseParams::stall_limits() const {
  StallLimits s;
  s.steps = stall_steps;
  s.residual_factor = stall_residual_factor;
  s.max_outer_iterations = fluid.max_outer_iterations;
  s.outer_tolerance = fluid.outer_tolerance;
  return s;
}

}  // namespace frazil::coupling
