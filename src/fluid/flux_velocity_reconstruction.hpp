#pragma once
// Cell velocity rebuilt from the face mass fluxes (fvc::reconstruct in OpenFOAM; the
// balanced-force form of CFD-DEM solvers such as denseParticleFoam; method.md §2.3, "Cell
// velocities from the face fluxes"):
//
//   u_c = M_c^-1 sum_f n_f F_f / rho,    M_c = sum_f n_f n_f^T |S_f|,   n_f = S_f / |S_f|,
//
// over all faces of the cell (boundary faces with their own fluxes, 0 on walls). The least-
// squares fit of one vector to the face-normal velocities F_f/(rho |S_f|): exact for a uniform
// u on any mesh, and on a Cartesian cell u_x is the mean of the east and west face velocities,
// so the cell velocities of a channel column carry exactly the flux of the faces beside them
// (continuity makes that the flow rate). In 2D the z-row of M is left out.
//
// With the cell gradients grad u_i, the linear variation of u between the centroid and the face
// centroids is taken out of the face velocities first,
//
//   u_c = M_c^-1 sum_f n_f [F_f / rho - (grad u_c (x_f - x_c)) . S_f],
//
// exact for a linear u on any mesh (given its gradient). Without it a tetrahedron, whose faces
// do not come in opposite pairs, loses O(h grad u) of u. A cell whose face moments
// sum_f |S_f| n_f n_f^T (x_f - x_c)_k vanish (rectangles, parallelograms, parallelepipeds:
// opposite faces cancel) gets no term: the plain fit is exact for linear u there, and keeps its
// bits and the column sums above.

#include <array>
#include <span>

#include "core/types.hpp"
#include "fluid/fields.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

// u (n_cells per component) from flux (n_faces, kg/s; kg/(m s) in 2D).
void reconstruct_velocity_from_fluxes(const mesh::Mesh& mesh, Real density,
                                      std::span<const Real> flux, VectorField& u);

// The same with the linear variation taken out; grad_u[i] (n_cells) the gradient of u_i [1/s].
void reconstruct_velocity_from_fluxes(const mesh::Mesh& mesh, Real density,
                                      std::span<const Real> flux,
                                      const std::array<GradientField, 3>& grad_u, VectorField& u);

}  // namespace frazil::fluid
