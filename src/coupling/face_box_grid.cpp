// Uniform grid over face bounding boxes (face_box_grid.hpp).

#include "coupling/face_box_grid.hpp"

#include <algorithm>
#include <cmath>

namespace frazil::coupling {

FaceBoxGrid::FaceBoxGrid(std::span<const Box3> boxes) : n_boxes_(static_cast<Index>(boxes.size())) {
  start_.assign(2, 0);
  if (boxes.empty()) return;
  Box3 all;
  Real extent_sum = 0;
  for (const Box3& b : boxes) {
    all.extend(b);
    extent_sum += b.sizes().maxCoeff();
  }
  lo_ = all.min();
  hi_ = all.max();
  const Vec3 span = hi_ - lo_;
  h_ = extent_sum / static_cast<Real>(boxes.size());
  if (!(h_ > 0)) h_ = span.maxCoeff() > 0 ? span.maxCoeff() : Real{1};
  const double max_cells = 4.0 * static_cast<double>(boxes.size()) + 64.0;
  double n[3];
  for (;;) {
    for (int d = 0; d < 3; ++d) n[d] = std::max(1.0, std::ceil(span[d] / h_));
    if (n[0] * n[1] * n[2] <= max_cells) break;
    h_ *= 1.5;  // too many cells for the boxes: coarser
  }
  for (int d = 0; d < 3; ++d) n_[d] = static_cast<Index>(n[d]);
  const std::size_t n_cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  start_.assign(n_cells + 1, 0);
  auto for_each_cell = [&](const Box3& b, auto&& visit) {
    Index lo[3], hi[3];
    cell_range(b, lo, hi);
    for (Index k = lo[2]; k <= hi[2]; ++k)
      for (Index j = lo[1]; j <= hi[1]; ++j)
        for (Index i = lo[0]; i <= hi[0]; ++i) visit((k * n_[1] + j) * n_[0] + i);
  };
  for (const Box3& b : boxes) for_each_cell(b, [&](Index c) { ++start_[c + 1]; });
  for (std::size_t c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
  entry_.resize(static_cast<std::size_t>(start_[n_cells]));
  std::vector<Index> fill(start_.begin(), start_.end() - 1);
  for (Index k = 0; k < n_boxes_; ++k)
    for_each_cell(boxes[k], [&](Index c) { entry_[fill[c]++] = k; });
}

void FaceBoxGrid::cell_range(const Box3& box, Index lo[3], Index hi[3]) const {
  for (int d = 0; d < 3; ++d) {
    auto cell = [&](Real x) {
      const Real t = std::floor((x - lo_[d]) / h_);
      return static_cast<Index>(std::clamp(t, Real{0}, static_cast<Real>(n_[d] - 1)));
    };
    lo[d] = cell(box.min()[d]);
    hi[d] = cell(box.max()[d]);
  }
}

void FaceBoxGrid::query(const Box3& query, std::vector<Index>& out) const {
  out.clear();
  if (n_boxes_ == 0) return;
  const Box3 all(lo_, hi_);
  if (!all.intersects(query)) return;
  Index lo[3], hi[3];
  cell_range(query, lo, hi);
  for (Index k = lo[2]; k <= hi[2]; ++k)
    for (Index j = lo[1]; j <= hi[1]; ++j)
      for (Index i = lo[0]; i <= hi[0]; ++i) {
        const Index c = (k * n_[1] + j) * n_[0] + i;
        out.insert(out.end(), entry_.begin() + start_[c], entry_.begin() + start_[c + 1]);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace frazil::coupling
