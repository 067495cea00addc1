#pragma once
// Uniform cell-list grid for contact candidates (method.md §3.4 step 2).
//
// Cells of size h >= 2 r_max + delta, so every pair with gap D = |x_j - x_i| - r_i - r_j
// < delta lies in neighbouring cells (3x3 in 2D, z ignored; 3x3x3 in 3D). Built by a
// counting sort of particles by cell (no per-cell containers): `order()` lists particles
// cell by cell, `cell_start()` is the CSR offset of each cell. The cell count is bounded by
// ~4 N (h is enlarged if the particles spread over a huge box).

#include <span>
#include <vector>

#include "core/types.hpp"

namespace frazil::particles {

class CellGrid {
 public:
  void build(std::span<const Vec3> x, Real cell_size, int dim);

  Real cell_size() const { return h_; }
  int dim() const { return dim_; }
  const std::vector<Index>& order() const { return order_; }
  const std::vector<Index>& cell_start() const { return start_; }
  const std::vector<Index>& cell_of_particle() const { return cell_; }
  Index n_cells() const { return static_cast<Index>(start_.size()) - 1; }
  // Cell coordinates and linear index (clamped into the grid).
  void coords(const Vec3& x, Index c[3]) const;
  Index linear(Index cx, Index cy, Index cz) const { return (cz * n_[1] + cy) * n_[0] + cx; }
  const Index* extent() const { return n_; }

 private:
  Vec3 lo_ = Vec3::Zero();
  Real h_ = 1;
  int dim_ = 3;
  Index n_[3] = {1, 1, 1};
  std::vector<Index> start_, order_, cell_;
};

}  // namespace frazil::particles
