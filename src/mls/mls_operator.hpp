#pragma once
// Precomputed MLS operators: CSR rows of shape-function coefficients for a fixed set
// of evaluation points, applied to a field with one sparse product per use
// (method.md §1.5, last item; §1.7 for how the fluid solver uses the derivatives).
//
// Row r belongs to evaluation point x_r (a cell centroid, a face Gauss point, a
// boundary point) owned by stencil o = eval_owner[r] (the owner cell: shift, scale
// and kernel support come from owner_points[o]). Its coefficients give, for every
// derivative component c ≤ max_derivative (numbered like the basis:
// polynomial_basis.hpp; 0 value, 1..d gradient, packed Hessian xx,xy,(xz),yy,(yz),(zz),
// then third derivatives, diffuse):
//   (D^{α_c} u)(x_r) ≈ Σ_{nz in row r} coefficient(nz, c) · field[column(nz)].
// Columns index the field array laid out as the StencilBuilder's ids:
// [node values (cells) ..., extra-point values (Dirichlet boundary faces) ...].
//
// Robustness (§1.5): a row whose Cholesky and QR solves both fail is recomputed on a
// stencil enlarged by 50 % (re-queried from the builder), then at lower degrees down to
// 0, then as the nearest-node value; stats() counts each case. No logging inside.
//
// Usage (gradients at cell centroids and values at face Gauss points, 2D quadratic):
//   mls::StencilBuilder builder(2, centroids, dirichlet_face_points);
//   mls::StencilOptions so;  so.dim = 2;  so.degree = 2;
//   mls::Stencils st = builder.build(centroids, so, near_boundary_flags);
//   mls::OperatorOptions oo;  oo.shape.dim = 2;  oo.shape.degree = 2;
//   oo.shape.max_derivative = 2;
//   std::vector<Index> self(n_cells);  std::iota(self.begin(), self.end(), 0);
//   mls::MlsOperator grad = mls::build_operator(builder, st, centroids, centroids, self, oo);
//   if (!grad.stats().all_at_requested_degree()) log(grad.stats());
//   std::vector<Real> g(n_cells * 2), hess(n_cells * 3);
//   grad.apply_gradient(u, g);      // u: n_cells + n_dirichlet_points values
//   grad.apply_hessian(u, hess);    // g[r*2 + k] = ∂u/∂x_k at centroid r
//   // Gauss points of face f belong to its owner cell: eval_owner[r] = owner(f).

#include <span>
#include <vector>

#include "core/types.hpp"
#include "mls/mls_stats.hpp"
#include "mls/shape_functions.hpp"
#include "mls/stencil.hpp"

namespace frazil::mls {

struct OperatorOptions {
  ShapeOptions shape;              // dim, degree, max_derivative, full/diffuse, kernel, thresholds
  bool enlarge_on_failure = true;  // fallback (1) of §1.5
  Real enlarge_factor = 1.5;       // new k = ceil(factor × old stencil size), > 1
  Real extra_radius_factor = 1.0;  // extra points joining a re-queried stencil (StencilOptions)
};

class MlsOperator {
 public:
  Index n_rows() const { return static_cast<Index>(offsets_.size()) - 1; }
  Index n_columns() const { return n_columns_; }
  Index n_nonzeros() const { return static_cast<Index>(columns_.size()); }
  int dim() const { return dim_; }
  int max_derivative() const { return max_derivative_; }
  int n_components() const { return n_comp_; }

  // out[r] = component c at row r. field.size() == n_columns(), out.size() == n_rows().
  void apply(int component, std::span<const Real> field, std::span<Real> out) const;
  void apply_value(std::span<const Real> field, std::span<Real> out) const { apply(0, field, out); }
  // out[r * dim + k] = ∂u/∂x_k at row r (needs max_derivative ≥ 1).
  void apply_gradient(std::span<const Real> field, std::span<Real> out) const;
  // out[r * nh + h], nh = dim(dim+1)/2, packed xx, xy, (xz), yy, (yz), (zz) (max_derivative ≥ 2).
  void apply_hessian(std::span<const Real> field, std::span<Real> out) const;
  // General block: out[r * count + i] = component first + i at row r.
  void apply_block(int first, int count, std::span<const Real> field, std::span<Real> out) const;

  std::span<const Index> offsets() const { return offsets_; }
  std::span<const Index> row_columns(Index r) const {
    return {columns_.data() + offsets_[r], static_cast<std::size_t>(offsets_[r + 1] - offsets_[r])};
  }
  Index column(Index nz) const { return columns_[nz]; }
  Real coefficient(Index nz, int component) const {
    return coeffs_[static_cast<std::size_t>(nz) * n_comp_ + component];
  }
  // Degree actually used by row r (< requested after a fallback, −1 = nearest node).
  int row_degree(Index r) const { return row_degree_[r]; }
  const MlsStats& stats() const { return stats_; }

 private:
  friend MlsOperator build_operator(const StencilBuilder&, const Stencils&, std::span<const Vec3>,
                                    std::span<const Vec3>, std::span<const Index>,
                                    const OperatorOptions&, std::span<const Real>);
  int dim_ = 2;
  int max_derivative_ = 0;
  int n_comp_ = 1;
  Index n_columns_ = 0;
  std::vector<Index> offsets_{0};
  std::vector<Index> columns_;
  std::vector<Real> coeffs_;  // [nz * n_comp + c]
  std::vector<int> row_degree_;
  MlsStats stats_;
};

// Builds the rows for eval_points (owned by stencils[eval_owner[r]], centred on
// owner_points[eval_owner[r]]). node_moments (optional, averaged basis §1.7): central
// moments per node id, stride basis_size(dim, degree), for all builder.n_total() ids.
// OpenMP over rows. Throws InputError on inconsistent sizes or options.
MlsOperator build_operator(const StencilBuilder& builder, const Stencils& stencils,
                           std::span<const Vec3> owner_points, std::span<const Vec3> eval_points,
                           std::span<const Index> eval_owner, const OperatorOptions& options,
                           std::span<const Real> node_moments = {});

}  // namespace frazil::mls
