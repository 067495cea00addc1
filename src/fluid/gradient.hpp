#pragma once
// Cell-centred gradient operators behind one interface, so that the MLS derivative operators of
// src/mls (degree 1-3, method.md §1.4) can replace the least-squares one without touching the
// solver stages.
//
// LeastSquaresGradient: weighted linear least squares over the vertex-neighbour cells
// (all cells sharing a point with cell P: the 3x3 block on quads) plus, for faces marked
// Dirichlet, the boundary face centroid carrying the boundary value (method.md §1.6: Dirichlet
// boundary nodes join the stencil, Neumann boundaries use the one-sided interior stencil):
//   min_g  sum_j w_j (phi_j - phi_P - g . r_j)^2,  r_j = x_j - x_P,  w_j = 1/|r_j|^2.
// Exact for linear fields on any mesh; second-order accurate on smooth meshes. One-sided or skewed
// stencils (wall cells) take a quadratic fit over two rings instead, and keep their one-ring
// linear fit as an alternate for sink jumps (set_entry_scale). The normal matrices are inverted
// once; applying the operator is one pass over the stencil.

#include <span>
#include <vector>

#include "core/types.hpp"
#include "fluid/fv_geometry.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

class GradientOperator {
 public:
  virtual ~GradientOperator() = default;
  // grad[c] for all cells from cell values and boundary face values (index f - n_internal;
  // only entries of faces the operator treats as Dirichlet are read).
  virtual void apply(std::span<const Real> cell_values, std::span<const Real> boundary_values,
                     std::span<Vec3> grad) const = 0;
};

class LeastSquaresGradient final : public GradientOperator {
 public:
  // dirichlet[fb] != 0 marks boundary faces whose value joins the stencil. The mesh must outlive
  // the operator (set_entry_scale refits from its geometry).
  LeastSquaresGradient(const mesh::Mesh& mesh, const std::vector<unsigned char>& dirichlet);
  void apply(std::span<const Real> cell_values, std::span<const Real> boundary_values,
             std::span<Vec3> grad) const override;

  // The stencil, for corrections linear in the stencil values (porous_jump.hpp adds a known
  // jump to the entries across a zone): cell c has entries k in [offset[c], offset[c + 1]),
  // grad_c = sum_k coeff[k] (phi_k - phi_c), phi_k the value of source[k]. Cells with a two-ring
  // quadratic fit also have the entries [alternate_offset[c], alternate_offset[c + 1]) of their
  // one-ring linear fit (an empty range for the others), stored after all the main entries.
  std::span<const Index> stencil_offset() const { return offset_; }
  std::span<const Index> alternate_offset() const { return alt_offset_; }
  std::span<const Index> stencil_source() const { return source_; }
  std::span<const Vec3> stencil_coeff() const { return coeff_; }

  // Per-entry factors theta_k on the stencil differences (main and alternate entries),
  // grad_c = sum_k coeff[k] theta_k (phi_k - phi_c) (sink_consistent_gradient.hpp); empty = all
  // 1 (the plain fit). A cell whose main stencil has a factor != 1 and that has an alternate
  // uses the alternate: theta makes a fit exact for a Darcy profile across a sink jump only
  // when each entry sees the jump half-way (one ring); a two-ring fit reaches cells across two
  // or more jumps (a one-cell dense column), whose drops theta = 1 for the far cell ignores.
  // On the clear side of a jump (theta_k < 1) the entry's weight is multiplied by theta_k as well
  // and the cell's fit solved again: a clear cell's pressure is set by its inertia, not by the
  // Darcy balance that theta assumes, so the nearly impermeable neighbour (theta ~ 1e-5) drops out
  // and the clear cell takes the one-sided fit of its own side instead of a slope flattened
  // towards the deposit (the fit stays exact for the Darcy profile).
  void set_entry_scale(std::vector<Real> theta);
  std::span<const Real> entry_scale() const { return scale_; }
  // The coefficients in use: stencil_coeff() with the clear-side refits of set_entry_scale.
  std::span<const Vec3> active_coeff() const { return refit_.empty() ? coeff_ : refit_; }
  // Whether cell c uses its alternate (one-ring linear) entries under the current factors.
  bool uses_alternate(Index c) const { return !use_alt_.empty() && use_alt_[c] != 0; }

 private:
  // Stencil entry: source >= 0 is a cell id, source < 0 is boundary face -(source + 1).
  std::vector<Index> offset_;
  std::vector<Index> source_;
  std::vector<Vec3> coeff_;
  std::vector<Index> alt_offset_;
  const mesh::Mesh* mesh_;  // for the refits of set_entry_scale
  std::vector<Real> scale_;
  std::vector<Vec3> refit_;             // active coefficients when a refit was needed, else empty
  std::vector<unsigned char> use_alt_;  // per cell; empty = no cell uses its alternate
};

// Gradient of a field at the centroid of boundary face f with the Dirichlet value phi_b, from its
// owner cell P: grad_P extrapolated to x_f with a Hessian estimate (least squares of the face
// neighbours' gradient differences), its normal derivative replaced by the quadratic one-sided
// value 2 (phi_b - phi_P)/delta - grad_P . n (delta the wall distance). Second-order accurate
// where grad_P is (the plain grad_P and the two-point (phi_b - phi_P)/delta are first order).
// On skewed boundary cells phi and grad are first carried to the foot x_f - delta n of the
// normal through x_f.
Vec3 boundary_face_gradient(const mesh::Mesh& mesh, const FvGeometry& geom, Index f,
                            std::span<const Real> cell_values, std::span<const Vec3> grad,
                            Real boundary_value);

}  // namespace frazil::fluid
