#pragma once
// Uniform grid over the bounding boxes of a set of faces, to find the faces near a particle in
// O(1) (mesh_boundary_faces.hpp).
//
// The grid spans the union of the boxes with cubic cells of side h = the mean largest extent of
// a box (one face per cell or so on a uniform surface mesh), enlarged if needed to keep the cell
// count below 4 n + 64 (n boxes); a direction in which the boxes are flat (z in 2D) gets one
// cell. Each box is listed in every cell it overlaps (CSR). A query lists, once each and in
// increasing order, the boxes listed in the cells that a query box overlaps: a superset of the
// boxes that overlap it. Building costs O(n + entries), a query O(cells visited + hits).

#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "core/types.hpp"

namespace frazil::coupling {

using Box3 = Eigen::AlignedBox<Real, 3>;

class FaceBoxGrid {
 public:
  FaceBoxGrid() = default;
  explicit FaceBoxGrid(std::span<const Box3> boxes);

  Index n_boxes() const { return n_boxes_; }
  Real cell_size() const { return h_; }
  // Replaces `out` by the indices of the boxes listed in the cells that `query` overlaps.
  void query(const Box3& query, std::vector<Index>& out) const;

 private:
  void cell_range(const Box3& box, Index lo[3], Index hi[3]) const;

  Index n_boxes_ = 0;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
  Real h_ = 1;
  Index n_[3] = {1, 1, 1};
  std::vector<Index> start_;  // CSR: boxes of cell c are entry_[start_[c], start_[c + 1])
  std::vector<Index> entry_;
};

}  // namespace frazil::coupling
