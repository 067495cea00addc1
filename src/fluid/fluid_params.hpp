#pragma once
// Parameters of the incompressible Navier–Stokes solver (method.md §1.9–§2.7).
//
// Plain struct with defaults; the case reader (core/config, later) fills it from the [fluid]
// table of case.toml, the key being the member name (e.g. `relax_velocity = 0.7`), and linear
// solver settings from [fluid.momentum_solver] / [fluid.pressure_solver]. Units SI.

#include <string>

#include "core/types.hpp"
#include "linalg/linear_solver.hpp"

namespace frazil::fluid {

struct FluidParams {
  // --- physical properties -------------------------------------------------------------------
  Real density = 1.0;    // rho [kg/m^3], > 0
  Real viscosity = 1.0;  // mu [Pa s], > 0: used unless set_viscosity_field() gives a cell field

  // --- discretisation ------------------------------------------------------------------------
  // Degree p of the face reconstruction (method.md §1.7): 1 = linear with the least-squares
  // gradient (2nd-order scheme); 2, 3 = MLS quadratic / cubic reconstruction at the face Gauss
  // points by deferred correction (mls_face_reconstruction.hpp) and the face-integral MLS
  // pressure gradient (mls_gradient.hpp).
  int order = 1;
  // Convective face value: (1 - central_blending) * upwind-biased reconstruction
  // + central_blending * mean of the two reconstructions (method.md §1.9); [0, 1].
  Real central_blending = 0.0;
  // Include the explicit transpose viscous term mu (grad u)^T . S (method.md §1.10).
  bool viscous_transpose = true;
  // Viscosity in the porous Darcy sink mu/K: "fluid" (the constant `viscosity`) or "mixture"
  // (the cell viscosity field) — method.md §4.5.
  std::string porous_viscosity = "fluid";

  // Cell velocities rebuilt from the corrected face fluxes (flux_velocity_reconstruction.hpp,
  // method.md §2.3): u_c = reconstruct(F/rho), and the momentum predictor and the Rhie–Chow
  // prediction take the cell pressure gradient that makes the momentum equation hold for that
  // u_c, so the cell velocities agree with continuity beside a deposit whose resistance is a
  // steep implicit source. Order 1, simple or piso. Off by default (the coupled system sets it,
  // FluidSolver::set_cell_velocity_from_fluxes).
  bool cell_velocity_from_fluxes = false;

  // --- coupling algorithm --------------------------------------------------------------------
  // simple | simplec | piso. simple and simplec apply to steady solves and transient steps;
  // piso to transient steps (a steady solve with piso uses SIMPLE). simplec (Van Doormaal &
  // Raithby 1984, simple_solver.cpp): SIMPLE with the consistent pressure-correction
  // coefficient V/(a~ - sum_nb |a_nb|) and no pressure relaxation by default; it converges to
  // the same discrete solution as SIMPLE in fewer iterations (docs/validation/fluid.md, cavity).
  // Needs relax_velocity < 1 in steady solves (a~ - sum|a_nb| is floored at 1 % of a~).
  std::string algorithm = "simple";
  std::string time_scheme = "bdf2";  // bdf1 | bdf2 (BDF2 starts with BDF1 unless a previous
                                     // level was given by set_previous_level)
  Real relax_velocity = 0.7;         // alpha_u in (0, 1], implicit (Patankar) relaxation
  // alpha_p in (0, 1], or 0 = the algorithm's default: 0.3 for simple, 1 for simplec.
  Real relax_pressure = 0.0;
  int max_outer_iterations = 30;     // transient SIMPLE outer iterations per step, >= 1
  int max_steady_iterations = 5000;  // steady SIMPLE iterations, >= 1
  Real outer_tolerance = 1e-6;       // stop when all normalised residuals <= this, > 0
  int piso_correctors = 2;           // PISO pressure correctors per step, >= 1
  // Extra p' solves with the deferred non-orthogonal term T_f updated (method.md §2.4), >= 0,
  // or -1 = auto: 1 when the mesh's max non-orthogonality exceeds kAutoNonOrthogonalThresholdDeg,
  // else 0 (effective_non_orthogonal_correctors).
  // Without it steady SIMPLE diverges on split-square triangles (26.6 deg) once the mesh is fine
  // enough (method.md §2.4, "Non-orthogonal correctors").
  int non_orthogonal_correctors = -1;
  // Stop the run (frazil::RunError) when a residual exceeds divergence_factor times its first
  // value, a field becomes NaN/Inf, or a cell's speed exceeds divergence_speed_factor times the
  // largest speed the boundary conditions have set so far or the initial field had
  // (boundary_velocity_scale; the residuals are normalised, so a solution can grow without
  // bound while they stay O(1)).
  Real divergence_factor = 1e6;
  Real divergence_speed_factor = 1e3;

  // --- linear solvers (method.md §2.7) -------------------------------------------------------
  // method: momentum bicgstab_ilut (default) | bicgstab_amg; pressure cg_ic (default) | cg_amg.
  // The *_amg methods need a build with PETSc (linalg::linear_solver_available).
  linalg::LinearSolverSettings momentum_solver{"bicgstab_ilut", 1e-6, 0.0, 500, 1e-3, 2};
  linalg::LinearSolverSettings pressure_solver{"cg_ic", 1e-3, 0.0, 2000, 1e-5, 10};
};

// Throws frazil::InputError naming the offending member and its allowed range.
void validate(const FluidParams& params);

// Mesh non-orthogonality (deg) above which non_orthogonal_correctors = -1 gives 1 corrector.
inline constexpr Real kAutoNonOrthogonalThresholdDeg = 20.0;

// The number of non-orthogonal correctors to run: non_orthogonal_correctors when >= 0, else 1
// if max_non_orthogonality (rad, FvGeometry) > kAutoNonOrthogonalThresholdDeg, else 0.
int effective_non_orthogonal_correctors(const FluidParams& params, Real max_non_orthogonality);

// The pressure relaxation SIMPLE/SIMPLEC use: relax_pressure, or its algorithm default when 0.
Real effective_relax_pressure(const FluidParams& params);

}  // namespace frazil::fluid
