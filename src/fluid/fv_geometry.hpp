#pragma once
// Per-face finite-volume geometry for the compact (two-point) operators (method.md §2.4).
//
// d = x_N - x_P on internal faces, x_f - x_P on boundary faces. Over-relaxed decomposition
// (Jasak 1996): S_f = E_f + T_f, E_f = (|S_f|^2 / (d . S_f)) d, so that
//   grad(phi)_f . S_f ~= |S_f|^2/(d . S_f) (phi_N - phi_P) + grad(phi)_f . T_f.
// Linear interpolation weight w_f = (S . (x_N - x_f)) / (S . d): phi_f = w phi_P + (1-w) phi_N.
// That interpolation is the value at x'_f = w x_P + (1 - w) x_N on the line PN; the skewness
// offset x_f - x'_f is zero on Cartesian meshes and O(h) where the face centroid lies off PN
// (tetrahedra, split triangles); rhie_chow.cpp corrects the face velocity with it.
// Non-orthogonality of a face: the angle between d and S_f (0 on orthogonal meshes, 26.6 deg on
// the horizontal and vertical faces of split squares); |T_f| = |S_f| tan of it.

#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

struct FvGeometry {
  std::vector<Real> coeff;        // |S|^2 / (d . S)  (the implicit two-point coefficient, per face)
  std::vector<Vec3> t_vec;        // T_f = S_f - E_f  (deferred non-orthogonal part)
  std::vector<Real> weight;       // w_f (owner weight), 1 on boundary faces
  std::vector<Vec3> r_owner;      // x_f - x_P
  std::vector<Vec3> r_neighbour;  // x_f - x_N (zero on boundary faces)
  std::vector<Real> wall_distance;   // boundary faces: (x_f - x_P) . n  (> 0)
  std::vector<Vec3> skew;            // internal faces: x_f - (w x_P + (1 - w) x_N); zero on
                                     // boundary faces and where below 1e-10 |d| (round-off)
  Real max_non_orthogonality = 0.0;  // rad, max over internal faces of angle(d, S_f)
};

// Throws InputError if a face has d . S <= 0 (inverted or degenerate cells).
FvGeometry build_fv_geometry(const mesh::Mesh& mesh);

}  // namespace frazil::fluid
