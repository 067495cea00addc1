#pragma once
// Face mass fluxes by momentum interpolation (Rhie & Chow 1983), consistent with the
// under-relaxation and the time step (Majumdar 1988, Choi 1999; method.md §1.11, §2.3), written
// for the face-velocity defect delta_f = F_f - rho u_f . S_f (u_f: linear interpolation of the
// cell velocities of the same level):
//
//   F*_f = rho u*_f . S_f - rho D_f [ |S|^2/(d.S) (p_N - p_P) - (grad p)_f . E_f ]
//          + (1 - alpha) delta_f^(m-1) + c_f (beta1 delta_f^n + beta2 delta_f^(n-1))
//
//   u*   = HbyA - (V/a~) grad p per cell (the momentum predictor's velocity),
//   D_f  = V_f / a~_f,   c_f = (rho V/dt)_f / a~_f,   ()_f linear interpolation of V, a~, rho V/dt.
//
// The relaxation and old-time parts use the stored face fluxes of the previous outer iterate and
// time levels (through delta), not interpolated cell velocities. Taking D_f and c_f from the
// interpolated *coefficients* (not interpolating their ratios) makes the converged defect
//   delta_f = -rho V_f / (alpha a~_f - beta0 (rho V/dt)_f) [...] = -rho (V_f / a0_f) [...]
// (a0 the momentum diagonal without time and relaxation) exactly independent of alpha and dt:
// a steady state reached by time stepping is the steady solution for any dt, and a transient
// run does not carry a dt-dependent O(h^2) defect (interpolating V/a~ and (rho V/dt)/a~
// separately gives a first-order-in-dt error, docs/validation/fluid.md, Taylor–Green). The
// arithmetic a~_f is the harmonic mean of D (method.md §2.3, porous jumps). The pressure part is
// O(h^2) for smooth p and O(1) on a checkerboard. Boundary faces: fixed flux rho u_b . S on
// velocity (Dirichlet) faces, 0 on walls/symmetry, the same interpolation with the owner values
// (zero gradient) on pressure faces.
//
// Face-velocity corrections. The linear interpolation u_f = w u_P + (1 - w) u_N is the value at
// x'_f = w x_P + (1 - w) x_N and, for smooth u along PN, off by -1/2 w (1 - w) (d.grad)^2 u
// (d = x_N - x_P). In an interior cell these O(h^2) face errors cancel between opposite faces;
// in a wall cell continuity balances them against the exact wall flux, and only the pressure
// term D_f [...], D_f ~ h^2/mu, can close it: an O(mu) wall-normal pressure-gradient error in
// the wall layer, which caps the pressure order (Ethier–Steinman on 3D hexes,
// docs/validation/fluid.md, 3D manufactured solution). The interior face flux therefore adds
// rho kappa_f u_corr . S_f with
//
//   u_corr,i = (w grad u_i,P + (1 - w) grad u_i,N) . (x_f - x'_f)          (skewness)
//            - 1/2 w (1 - w) (grad u_i,N - grad u_i,P) . d              (Hermite, order 1 only)
//
//   kappa_f = (alpha a~_f - beta0 (rho V/dt)_f) / a~_f = a0_f / a~_f,
//
// so the converged defect is -rho (V_f/a0_f)[...] + rho u_corr . S, independent of alpha and dt
// like the rest. The skewness offset (FvGeometry::skew) is zero on Cartesian meshes and O(h) on
// tetrahedra and split triangles, where it is the dominant wall-cell error. The Hermite term is
// the quadratic (cubic Hermite) interpolation from the two cell values and gradients: exact to
// O(h^3) only with exact gradients; the least-squares gradients are second order, so it leaves
// an O(h^3) face error. That is a gain at order 1 (O(h^2) linear error) but caps the MLS degree
// 3 path (Kovasznay MLS; docs/validation/fluid.md, 3D manufactured solution), hence
// MomentumSystem::hermite_face_velocity is set only when FluidParams::order == 1, and not in a
// run with a porous sink, whose interfaces are kinks of u (momentum_predictor.cpp). On faces
// between two tetrahedra (order 1, FluidState::face_mean_u non-empty) the face-mean correction of
// tet_face_mean.hpp is added to u_corr as well: it turns the centroid value into the face mean
// (the centroid rule is not conservative on tets) and uses fitted gradients in the two terms.
//
// High-order pressure term (method.md §1.11, the default for MLS degrees p >= 2; FluidSolver
// passes pressure_jump): on internal faces the classical bracket is replaced by the face mean of
// the jump of the high-order pressure reconstructions, J_f = sum_G w_G [p_R(x_G) - p_L(x_G)]
// (MlsFaceIntegralGradient::face_jumps):
//
//   F*_f = rho u*_f . S_f - rho D_f |S|^2/(d.S) J_f + (memory terms as above),
//
// i.e. per Gauss point u_G . n = 1/2 [u_L(x_G) + u_R(x_G)] . n - (D_f/delta_f) [p_R - p_L](x_G),
// delta_f = |d.n|. u*_f here is still the linear interpolation (now including -(V/a~) grad p,
// which the classical form cancels); MlsFluxCorrection (mls_flux_correction.hpp) replaces the
// linear interpolation of the velocity by its Gauss-point mean 1/2 [u_L + u_R](x_G). The jump is
// O(h^(p+1)) for smooth p instead of the classical O(h^2) bracket, and O(1) on a checkerboard. The
// p' operator stays the compact one (p_coeff), and D_f = V_f/a~_f scales with alpha and dt like the
// classical term, so the converged flux is again free of alpha and dt: rho sum_G w_G u_G . S - rho
// (V_f/a0_f) |S|^2/(d.S) J_f. Boundary faces are not changed. Empty pressure_jump: classical term.

#include <span>
#include <vector>

#include "fluid/fluid_state.hpp"
#include "fluid/fv_geometry.hpp"
#include "fluid/momentum_predictor.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

struct FaceFluxPrediction {
  std::vector<Real> flux;     // F*_f [kg/s]
  std::vector<Real> p_coeff;  // rho D_f |S|^2/(d.S): the p' operator coefficient per face
  std::vector<Real> d_face;   // D_f (T_f part of the non-orthogonal correction)
  // F^H_f: F*_f without its pressure terms (the part -(V/a~) G of u*_f and the bracket), the
  // face flux of HbyA that the balanced rebuild of the cell velocities subtracts
  // (FluidSolver, cell_velocity_from_fluxes). Filled only when want_flux_without_pressure is set.
  bool want_flux_without_pressure = false;
  std::vector<Real> flux_without_pressure;
};

// Jumps of the cell porous sink (not the porous-jump face zone): u*_f and the stored levels'
// u_f take the owner weight w a'_P / (w a'_P + (1 - w) a'_N), a'_c = b_f + s_c (s_c the porous
// part of a~, MomentumSystem::porous_sink; b_f the interpolated rest of a~), i.e.
// interp(a' u*)/interp(a') across a jump of the porous sink and the geometric weight w wherever
// it is the same on both sides. The implicit source S_p (the particle drag coefficient) is left
// out: weighting by it destabilises the coupled filter case (docs/validation/coupling.md §7.1).
//
// h_rest_by_a: H'/a~ per cell (without the old-time and relaxation parts), as compute_hbya gives.
// momentum_grad_p: the cell pressure gradient G of the momentum equation when it is not
// state.grad_p (FluidParams::cell_velocity_from_fluxes). It enters u*_f and the E_f part of the
// pressure term, so the two still cancel for a linear p; the T_f part keeps the least-squares
// grad p, i.e. the bracket reads (G_f . S_f - (grad p)_f . T_f) - |S|^2/(d.S) (p_N - p_P). With
// G_f . E_f there, G would come back through T_f: G is rebuilt from the fluxes, and on
// tetrahedra (T_f up to 2.2 |S_f|) that loop diverged (docs/validation/coupling.md §7.4).
void predict_face_fluxes(const mesh::Mesh& mesh, const FvGeometry& geom, Real density,
                         const MomentumSystem& sys, const FluidState& state,
                         const VectorField& h_rest_by_a, FaceFluxPrediction& out,
                         std::span<const Real> pressure_jump = {},
                         const GradientField* momentum_grad_p = nullptr);

}  // namespace frazil::fluid
