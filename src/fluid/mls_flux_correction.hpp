#pragma once
// High-order face mass fluxes for degrees p >= 2 (method.md §1.11: the Rhie–Chow face velocity
// is built at the Gauss points from the high-order reconstructions, ½[u_L(x_G) + u_R(x_G)]).
//
// rhie_chow.cpp interpolates cell velocities linearly to the face centroid: for smooth fields
// that is O(h^2) from the face-averaged normal velocity (on uniform quads (u_P + u_N)/2 - face
// mean = h^2/6 d2u_n/dn2), so the discrete continuity equation alone caps every scheme at second
// order. This correction, added to the predicted fluxes F*_f before the pressure correction,
// replaces that interpolation by the Gauss-point quadrature of the MLS reconstructions:
//
//   internal faces:   dF_f = rho sum_G w_G [ (h_L(x_G) + h_R(x_G))/2 - (w h_P + (1-w) h_N) ] . S_f
//                     h = H'/a~ (one-sided stencils at the boundary). With the defect form of
//                     rhie_chow.cpp (memory terms (1 - alpha) delta^(m-1) + c_f beta delta^n),
//                     a flux added every iteration converges to dF / (alpha - c_f beta0); since
//                     h ~ (alpha - c beta0) u + D grad p at convergence, the converged flux is
//                     the Gauss-point quadrature of u, up to the interpolation error of
//                     D grad p / (alpha - c beta0) (O(h^2 D), below the scheme's error for the
//                     verified cases);
//   Dirichlet faces:  dF_f = rho sum_G w_G u_b(x_G) . S_f - rho u_b(x_f) . S_f  (face mean of the
//                     prescribed flux instead of its centroid value).
//
// The pressure term of rhie_chow.cpp stays the classical one (bracket O(h^2), method.md §1.11).

#include <span>
#include <vector>

#include "fluid/boundary_conditions.hpp"
#include "fluid/fields.hpp"
#include "fluid/fv_geometry.hpp"
#include "fluid/mls_face_reconstruction.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

// Boundary velocity at every boundary Gauss point q of quad (index as in quad.points; entries
// of internal faces are zero). Dirichlet faces use the patch profile of bcs at time t when it
// reproduces the face value of `boundary` (so a condition updated outside its profile, e.g. a
// pump-curve inlet, falls back to the face value); all other faces get the face value.
std::vector<Vec3> boundary_gauss_velocity(const mesh::Mesh& mesh, const mesh::FaceQuadrature& quad,
                                          const BoundaryFaceData& boundary,
                                          const BoundaryConditions* bcs, Real t);

class MlsFluxCorrection {
 public:
  MlsFluxCorrection(const mesh::Mesh& mesh, const MlsReconstructionOptions& options);

  // flux[f] += dF_f (see above). h_rest_by_a: H'/a~ per cell (compute_hbya).
  void apply(const mesh::Mesh& mesh, const FvGeometry& geom, Real density,
             const VectorField& h_rest_by_a, const BoundaryFaceData& boundary,
             const BoundaryConditions* bcs, Real t, std::vector<Real>& flux) const;

 private:
  MlsFaceReconstruction rec_;  // no Dirichlet nodes: h has no boundary value
};

}  // namespace frazil::fluid
