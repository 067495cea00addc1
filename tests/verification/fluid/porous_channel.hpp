// Set-up shared by the porous verification tests (test_porous_block, test_porous_jump): a 2D
// channel from mesh::make_channel_2d with a uniform inlet and slip walls, whose exact solution
// without a porous term is plug flow, solved to the tight tolerances the 1 % gates need.
#pragma once

#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {

// Density, viscosity and tolerances: the SIMPLE residual and both linear solvers (relative).
inline FluidParams tight_params(double rho, double mu, double outer_tolerance,
                                double linear_tolerance) {
  FluidParams prm;
  prm.density = rho;
  prm.viscosity = mu;
  prm.outer_tolerance = outer_tolerance;
  prm.pressure_solver.rel_tolerance = linear_tolerance;
  prm.momentum_solver.rel_tolerance = linear_tolerance;
  return prm;
}

// Uniform inlet velocity (U, 0) and symmetry on the top and bottom walls; the outlet keeps its
// default (pressure 0).
inline BoundaryConditions plug_flow_bcs(const mesh::Mesh& m, double U) {
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::uniform_inlet(Vec3(U, 0, 0)));
  bcs.set("bottom", PatchBc::symmetry());
  bcs.set("top", PatchBc::symmetry());
  return bcs;
}

}  // namespace frazil::fluid
