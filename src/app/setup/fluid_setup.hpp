#pragma once
// The whole set-up of a fluid case (solver = "fluid"), built from the resolved case before
// anything runs, so that `frazil check` and `frazil run` find the same problems: the mesh
// ([mesh]), the solver parameters ([fluid]), steady or transient ([time]), the boundary
// conditions ([boundary.<patch>]), the initial state ([initial]), the face zones
// ([zone.<name>]: porous media, valves, baffles) and the monitors ([monitor.<name>]).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/monitors/monitor.hpp"
#include "app/run_settings.hpp"
#include "core/expression.hpp"
#include "core/resolved_config.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/pump_curve_inlet.hpp"
#include "fluid/valve.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/read_msh.hpp"

namespace frazil::app {

struct PorousZone {
  std::string name;
  std::vector<Index> faces;
  fluid::PorousJumpParams params;
};

struct FluidSetup {
  // Held by pointer: the boundary conditions, monitors and solver refer to it.
  std::unique_ptr<mesh::Mesh> mesh;
  // The mesh file's physical groups with no face on the fluid (no patch, no zone): warnings.
  std::vector<mesh_gmsh::UnplacedGroup> unplaced_groups;
  fluid::FluidParams params;
  bool steady = false;
  std::optional<TimeSettings> time;  // transient runs
  std::unique_ptr<fluid::BoundaryConditions> boundary;
  std::vector<std::unique_ptr<fluid::PumpCurveInlet>> pumps;  // updated after every step
  // Set when the case gives [initial] (else the solver starts from rest).
  std::optional<expr::VectorExpression> initial_velocity;
  std::optional<expr::Expression> initial_pressure;
  std::vector<PorousZone> porous_zones;
  // [zone.<name>] type = "valve": porous jump zones after the porous media, updated after every
  // step (fluid/valve.hpp).
  std::vector<std::unique_ptr<fluid::Valve>> valves;
  std::vector<std::unique_ptr<Monitor>> monitors;

  // A few lines for `frazil check` and the log: mesh, solver, patches, zones, monitors.
  std::string summary() const;
};

// Throws InputError (config::CaseError listing every problem of the boundary conditions, zones
// and monitors at once).
FluidSetup build_fluid_setup(const config::ResolvedConfig& config);

// The solver of the set-up: its boundary conditions, porous jump zones (the porous media, then
// the valves in their current state) and initial state ([initial], else rest). The set-up must
// outlive it.
std::unique_ptr<fluid::FluidSolver> make_fluid_solver(const FluidSetup& setup);

// FluidParams from [fluid] (density, viscosity, relaxation, tolerances, algorithm, ...).
fluid::FluidParams read_fluid_params(const config::ResolvedConfig& config);
// Sets the [fluid] solver keys on `p` and leaves the rest as it is (the filter case starts from
// its own defaults). read_fluid_params is this on a default FluidParams.
void apply_fluid_keys(const config::ResolvedConfig& config, fluid::FluidParams& p);

}  // namespace frazil::app
