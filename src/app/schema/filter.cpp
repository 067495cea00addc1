// [mesh], [fluid], [particles], [injection], [coupling]: the keys of the filter-clogging case
// (case.kind = "filter"; src/coupling/filter_case.hpp). Defaults are the paper's set-up
// (Marechal et al. 2014 §4, references.md §14), so a case file lists only what it changes.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_mesh(config::Schema& schema) {
  auto s = schema.section("mesh", "Built-in 2D channel mesh (quads) with the filter face zone.");
  s.real("length", "m").positive().default_value(0.10).doc("Channel length (flow along +x).");
  s.real("height", "m").positive().default_value(0.025).doc("Channel height (the pipe diameter).");
  s.real("filter_x", "m")
      .positive()
      .default_value(0.05)
      .doc("Position of the ideal filter across the channel; snapped to the nearest grid line.");
  s.integer("nx").min(2).default_value(100).doc("Cells along the channel.");
  s.integer("ny").min(2).default_value(25).doc(
      "Cells across the channel; keep cells larger than the particles (paper §3.2).");
}

void declare_fluid(config::Schema& schema) {
  auto s = schema.section("fluid", "Carrier liquid (jet fuel) and its solver settings.");
  s.real("inlet_velocity", "m/s").positive().default_value(0.1).doc("Uniform inlet velocity.");
  s.real("density", "kg/m^3").positive().default_value(850.0).doc("Fuel density.");
  s.real("viscosity", "Pa s").positive().default_value(1e-3).doc("Fuel dynamic viscosity.");
  s.integer("max_outer_iterations")
      .positive()
      .default_value(20)
      .doc("Transient SIMPLE outer iterations per time step, at most.");
  s.real("outer_tolerance", "-")
      .positive()
      .default_value(1e-5)
      .doc("Outer iterations stop when every normalised residual is below this.");
  s.real("relax_velocity", "-")
      .greater_than(0.0)
      .max(1.0)
      .default_value(0.8)
      .doc("Implicit under-relaxation of the momentum equation.");
  s.real("relax_pressure", "-")
      .greater_than(0.0)
      .max(1.0)
      .default_value(0.3)
      .doc("Under-relaxation of the pressure correction.");
}

void declare_particles(config::Schema& schema) {
  auto s = schema.section("particles", "Lagrangian ice particles: drag and hard contacts.");
  s.enumeration("drag", {"paper", "schiller_naumann", "di_felice"})
      .default_value("schiller_naumann")
      .doc("Single-particle drag law (consistent mode blends it with Ergun in the deposit).");
  s.enumeration("buoyancy", {"archimedes", "pressure_gradient"})
      .default_value("archimedes")
      .doc("Buoyancy as Archimedes' force or as the fluid pressure-gradient force.");
  s.enumeration("solver", {"apgd", "uzawa", "pgs"})
      .default_value("apgd")
      .doc("Contact solver: accelerated projected gradient (fastest), Uzawa (paper), PGS.");
  s.real("tolerance_relative", "-")
      .positive()
      .max(0.1)
      .default_value(1e-3)
      .doc("Contact tolerance: largest overlap allowed, relative to the smallest radius.");
}

void declare_injection(config::Schema& schema) {
  auto s = schema.section("injection", "Ice particles released at the inlet.");
  s.real("concentration_ppm", "ppm")
      .positive()
      .max(1e5)
      .default_value(10000.0)
      .doc("Ice volume (1 - porosity) V_p per volume of fuel fed (the paper's 10 000 ppm).");
  s.real("ice_density", "kg/m^3").positive().default_value(917.0).doc("Density of ice.");
  s.real("porosity", "-")
      .min(0.0)
      .less_than(1.0)
      .default_value(0.5)
      .doc("Intra-particle porosity, filled with fuel (paper: 0.1-0.5).");
  s.real("r_min", "m").positive().default_value(150e-6).doc("Smallest particle radius.");
  s.real("r_max", "m").positive().default_value(250e-6).doc("Largest particle radius.");
  s.integer("seed").non_negative().default_value(20140401).doc(
      "Seed of the random positions and radii: the same seed gives the same run, bit for bit.");
  s.real("stop_time", "s")
      .positive()
      .optional()
      .doc("No injection after this time; default: inject for the whole run.");
}

void declare_coupling(config::Schema& schema) {
  auto s = schema.section("coupling", "Two-way coupling between the fuel and the particles.");
  s.enumeration("mode", {"consistent", "paper"})
      .default_value("consistent")
      .doc(
          "consistent: one blended drag closure, its reaction is the fluid's only fluid-solid "
          "term; paper: mixture viscosity + Carman-Kozeny sink + single-particle drag (§4.5).");
}

}  // namespace frazil::app::schema
