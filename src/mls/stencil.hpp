#pragma once
// MLS stencils: for each owner point, its k nearest nodes (method.md §1.6), stored
// in CSR arrays.
//
//   k = 9, 16, 25 (2D) and 15, 30, 56 (3D) for p = 1, 2, 3 (2.5–3.75 × m), or set;
//   k × 1.5 for owners the caller flags as near a boundary (one-sided stencils need it);
//   optionally (complete_ties) grown to the whole shell of nodes tied with the k-th nearest
//   (|x_j − q| ≤ (1 + kTieTolerance) r_k): on uniform quads the 16 nearest of a centroid
//   are 13 nodes plus 3 of the 8 at distance √5 h, picked by the kd-tree's order, so the
//   stencil is asymmetric; with the whole shell it is the symmetric 21-node set;
//   plus "extra" points (boundary face centroids / Gauss points carrying Dirichlet
//   boundary values) that lie within extra_radius_factor × the stencil radius.
//
// Node ids: 0..n_nodes−1 are the searched nodes (cell centroids), n_nodes + e the
// extra point e. A field to be reconstructed is therefore laid out as
// [cell values..., extra-point values...] (MlsOperator::n_columns()). Pass extra
// points only for Dirichlet patches; Neumann/outlet cells use the one-sided interior
// stencil (§1.6). The owner itself is in its stencil when it is one of the nodes.
//
// Usage:
//   StencilBuilder builder(2, centroids, wall_face_centroids);
//   StencilOptions so;  so.dim = 2;  so.degree = 2;
//   Stencils st = builder.build(centroids, so, is_boundary_cell);
//   for (Index id : st[cell]) ...;

#include <cstdint>
#include <span>
#include <vector>

#include "core/types.hpp"
#include "mls/point_index.hpp"

namespace frazil::mls {

// The §1.6 table; degree 0 (fallback only) uses the degree-1 size.
int default_stencil_size(int dim, int degree);

struct StencilOptions {
  int dim = 2;
  int degree = 1;
  Index k = 0;                     // nodes per stencil, 0 = default_stencil_size(dim, degree)
  Real boundary_factor = 1.5;      // k multiplier for owners flagged near_boundary, ≥ 1
  Real extra_radius_factor = 1.0;  // extra points within this × stencil radius join, ≥ 0
  bool complete_ties = false;      // add every node tied with the k-th nearest (see above)
};

// Relative distance tolerance under which two nodes count as tied (complete_ties).
inline constexpr Real kTieTolerance = 1e-9;

// Throws InputError naming the offending field.
void validate(const StencilOptions& options);

// Compressed rows: stencil i holds nodes[offsets[i] .. offsets[i+1]).
struct Stencils {
  std::vector<Index> offsets{0};
  std::vector<Index> nodes;

  Index size() const { return static_cast<Index>(offsets.size()) - 1; }
  std::span<const Index> operator[](Index i) const {
    return {nodes.data() + offsets[i], static_cast<std::size_t>(offsets[i + 1] - offsets[i])};
  }
  Index max_size() const;
};

class StencilBuilder {
 public:
  // nodes are searched by k-NN; extra_points only join by radius. Both must outlive
  // the builder.
  StencilBuilder(int dim, std::span<const Vec3> nodes, std::span<const Vec3> extra_points = {});

  // One stencil per owner point; near_boundary (empty or one flag per owner) selects
  // the enlarged size. Parallel over owners (OpenMP).
  Stencils build(std::span<const Vec3> owners, const StencilOptions& options,
                 std::span<const std::uint8_t> near_boundary = {}) const;

  // One stencil: the min(k, n_nodes) nearest nodes of q, closest first (with complete_ties:
  // plus all nodes within (1 + kTieTolerance) × the k-th distance), then the extra points
  // within extra_radius_factor × (distance of the farthest of them).
  void query(const Vec3& q, Index k, Real extra_radius_factor, std::vector<Index>& out,
             bool complete_ties = false) const;

  int dim() const { return dim_; }
  Index n_nodes() const { return static_cast<Index>(nodes_.size()); }
  Index n_extra() const { return static_cast<Index>(extra_.size()); }
  Index n_total() const { return n_nodes() + n_extra(); }
  const Vec3& position(Index id) const {
    return id < n_nodes() ? nodes_[id] : extra_[id - n_nodes()];
  }

 private:
  int dim_;
  std::span<const Vec3> nodes_;
  std::span<const Vec3> extra_;
  PointIndex node_index_;
  PointIndex extra_index_;
};

}  // namespace frazil::mls
