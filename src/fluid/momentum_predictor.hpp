#pragma once
// Momentum predictor (method.md §2.1-2.2, §1.9-1.10): assembly and solution of
//
//   a_P u_P + sum_nb a_nb u_nb = b_P - V_P (grad p)_P            (per velocity component)
//
//   convection  implicit first-order upwind, deferred correction to the reconstructed
//               upwind-biased face value (blended with central), Khosla & Rubin 1974;
//   diffusion   implicit two-point mu_f |S|^2/(d.S), deferred non-orthogonal part
//               mu_f grad(u)_f . T_f and transpose term mu_f (grad u)_f^T . S_f;
//   time        BDF1/BDF2 (TimeDiscretisation);
//   sinks       porous a_P += V (mu/K + beta |U|) (implicit, Picard on |U|), implicit source
//               a_P += V S_p; explicit source b_P += V S_u;
//   relaxation  implicit (Patankar): a_P/alpha, b += (1 - alpha) a_P/alpha u^(m-1).
//
// The parts of b are kept apart (rest / old-time / relaxation) because the Rhie–Chow
// interpolation (rhie_chow.hpp) treats the last two with stored face fluxes (method.md §2.3).

#include <array>
#include <vector>

#include "fluid/fluid_params.hpp"
#include "fluid/fluid_state.hpp"
#include "fluid/fv_geometry.hpp"
#include "fluid/fv_pattern.hpp"
#include "linalg/linear_solver.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

struct MomentumSystem {
  linalg::CsrMatrix matrix;                     // relaxed common diagonal a~ and a_nb
  std::vector<Real> a_tilde;                    // common relaxed diagonal a~ = a_P / alpha
  std::array<std::vector<Real>, 3> diag_extra;  // per-component additions (symmetry), relaxed
  std::array<std::vector<Real>, 3> rhs_rest;    // b without grad p, old-time, relaxation
  std::array<std::vector<Real>, 3> rhs_time;    // rho V/dt (beta1 u^n + beta2 u^(n-1))
  std::array<std::vector<Real>, 3> rhs_relax;   // (1 - alpha) a~_i u^(m-1)
  std::vector<Real> time_coeff;                 // rho V / dt (0 when steady)
  TimeDiscretisation time;
  Real alpha = 1.0;
  // Component diagonal a~_i = a_tilde + diag_extra[i].
  Real diag(int i, Index c) const { return a_tilde[c] + diag_extra[i][c]; }
};

struct MomentumInputs {
  const mesh::Mesh& mesh;
  const FvGeometry& geom;
  const FvPattern& pattern;
  const FluidParams& params;
  const FluidState& state;
  TimeDiscretisation time;
  Real alpha_u;
};

void assemble_momentum(const MomentumInputs& in, MomentumSystem& sys);

struct MomentumReport {
  std::array<Real, 3> residual{0.0, 0.0, 0.0};  // normalised initial residuals
  int iterations = 0;                           // linear iterations, summed over components
  bool converged = true;
};

// Solves for u* (warm start from u), with the pressure gradient grad_p. `work` is scratch.
// Residuals are normalised with U_ref = max |u| over cells and boundary_velocity.
MomentumReport solve_momentum(const mesh::Mesh& mesh, const MomentumSystem& sys,
                              const GradientField& grad_p,
                              const std::vector<Vec3>& boundary_velocity,
                              linalg::LinearSolver& solver, linalg::CsrMatrix& work,
                              VectorField& u);

// H'/a~ (without old-time and relaxation parts) and HbyA = H/a~ (all parts) from the matrix
// and the velocity u: H_i = b_i - sum_nb a_nb u_nb,i.
void compute_hbya(const mesh::Mesh& mesh, const MomentumSystem& sys, const VectorField& u,
                  VectorField& h_rest_by_a, VectorField& hbya);

}  // namespace frazil::fluid
