#pragma once
// The driver shared by the fluid-only case kinds (cavity, channel, kovasznay; the set-ups are
// in fluid_kinds.cpp): solves the steady equations (fluid.steady) or steps in time, and writes
// the results folder:
//   series.csv         steady: one row per SIMPLE iteration (iteration, residual_u, residual_v,
//                      residual_w, residual_continuity, mass_imbalance); transient: one row per
//                      step (time, pressure_drop, flow_rate, outer_iterations, residuals)
//   fields.pvd fields/*.vtu   cell data velocity, pressure (and velocity_error, pressure_error
//                      where the kind has an exact solution); transient: every
//                      output.every_steps steps and at the end
//   figures/           velocity magnitude and pressure maps of the final state (2D meshes) and
//                      their figure data in figures/data/ (for `frazil plot`)
// and logs (and returns) the error against the kind's exact or reference solution.

#include <functional>
#include <optional>
#include <string>

#include "app/runner_registry.hpp"
#include "fluid/fluid_solver.hpp"
#include "mesh/mesh.hpp"

namespace frazil::app {

struct FluidCaseSetup {
  std::string kind;  // for messages
  mesh::Mesh mesh;
  fluid::FluidParams params;
  std::function<fluid::BoundaryConditions(const mesh::Mesh&)> boundary;
  std::optional<fluid::VectorFunction> initial_velocity;
  // Exact solution: VTK error fields and L2 errors (pressure compared after removing the mean
  // when `pressure_up_to_constant`).
  std::optional<fluid::VectorFunction> exact_velocity;
  std::optional<fluid::ScalarFunction> exact_pressure;
  bool pressure_up_to_constant = false;
  // Extra comparison of the final state (Ghia's tables, ...): a line for the log.
  std::function<std::string(const fluid::FluidSolver&)> reference_report;
  // Patches for the pressure drop and flow rate of the series (empty: not written).
  std::string inlet, outlet;
};

struct FluidCaseErrors {
  Real velocity_l2 = 0, velocity_l2_relative = 0;  // sqrt(sum V |u - u_exact|^2 / sum V)
  Real pressure_l2 = 0;
};

// FluidParams from [fluid] (density, viscosity, relaxation, tolerances, algorithm, ...).
fluid::FluidParams read_fluid_params(const config::ResolvedConfig& cfg);
// Sets the [fluid] solver keys on `p` and leaves the rest as it is (the filter case starts from
// its own defaults). read_fluid_params is this on a default FluidParams.
void apply_fluid_keys(const config::ResolvedConfig& cfg, fluid::FluidParams& p);

// Runs the set-up; returns the errors if it has an exact solution. Throws RunError if a steady
// solve does not converge within fluid.max_steady_iterations.
std::optional<FluidCaseErrors> run_fluid_case(RunContext& context, FluidCaseSetup setup);

}  // namespace frazil::app
