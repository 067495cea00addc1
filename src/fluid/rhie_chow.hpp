#pragma once
// Face mass fluxes by momentum interpolation (Rhie & Chow 1983), consistent with the
// under-relaxation and the time step (Majumdar 1988, Choi 1999; method.md §1.11, §2.3):
//
//   F*_f = rho (H'/a~)_f . S_f + (1 - alpha) F_f^(m-1) + (rho V/(dt a~))_f (beta1 F_f^n
//          + beta2 F_f^(n-1)) - rho D_f [ |S|^2/(d.S) (p_N - p_P) + (grad p)_f . T_f ]
//
// with D = V/a~ and ()_f linear interpolation. The relaxation and old-time parts use the stored
// face fluxes of the previous outer iterate and time levels, not interpolated cell velocities,
// so the converged flux does not depend on alpha or dt. Since H'/a~ ~ u + D grad p, the
// pressure part is D_f (grad p_f . E_f - compact gradient): O(h^2) for smooth p, O(1) on a
// checkerboard. Boundary faces: fixed flux rho u_b . S on velocity (Dirichlet) faces, 0 on
// walls/symmetry, the same interpolation with cell values on pressure (zero-gradient) faces.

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
};

void predict_face_fluxes(const mesh::Mesh& mesh, const FvGeometry& geom, Real density,
                         const MomentumSystem& sys, const FluidState& state,
                         const VectorField& h_rest_by_a, FaceFluxPrediction& out);

}  // namespace frazil::fluid
