#pragma once
// The fluid's boundary conditions from the case's [boundary.<patch>] tables
// (schema/boundary.cpp): one table per mesh patch, by the patch's own name. Every table must
// name a patch of the mesh (else an error at the table listing the patches, with the closest
// name, or saying that the mesh file's group of that name has no face on the fluid), and every
// patch must have a table (else one error per patch without one).

#include <memory>
#include <vector>

#include "core/resolved_config.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/pump_curve_inlet.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/read_msh.hpp"

namespace frazil::app {

struct BoundarySetup {
  fluid::BoundaryConditions conditions;
  // The pump_inlet patches: the runner updates each after every step (their conditions read
  // the pumps' current flow rate).
  std::vector<std::unique_ptr<fluid::PumpCurveInlet>> pumps;
};

// `density` is the fluid's (the pumps' inertance); `default_walls` are patches that are no-slip
// walls when the case gives them no table (the two sides of a baffle); `unplaced` are the mesh
// file's groups that made no patch (a table naming one says why it is no patch). Throws
// config::CaseError (an InputError) listing every problem found.
BoundarySetup build_boundary_conditions(const config::ResolvedConfig& config,
                                        const mesh::Mesh& mesh, Real density,
                                        const std::vector<std::string>& default_walls = {},
                                        const std::vector<mesh_gmsh::UnplacedGroup>& unplaced = {});

}  // namespace frazil::app
