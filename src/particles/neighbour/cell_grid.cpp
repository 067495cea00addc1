#include "particles/neighbour/cell_grid.hpp"

#include "particles/parallel.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace frazil::particles {

void CellGrid::coords(const Vec3& x, Index c[3]) const {
  for (int d = 0; d < 3; ++d) {
    const Real t = d < dim_ ? (x[d] - lo_[d]) / h_ : 0;
    c[d] = std::clamp(static_cast<Index>(std::floor(t)), Index(0), n_[d] - 1);
  }
}

void CellGrid::build(std::span<const Vec3> x, Real cell_size, int dim) {
  if (!(cell_size > 0)) throw RunError("cell grid: cell size must be > 0");
  dim_ = dim;
  h_ = cell_size;
  const auto n = static_cast<Index>(x.size());
  Vec3 lo = Vec3::Constant(0), hi = Vec3::Constant(0);
  for (Index p = 0; p < n; ++p) {
    // A NaN or infinite position would make the grid size below loop forever: stop instead.
    if (!x[p].allFinite()) {
      throw RunError(
          fmt::format("particle {} has a non-finite position ({}, {}, {}): the particle "
                      "step diverged (check the time step and the forces)",
                      p, x[p].x(), x[p].y(), x[p].z()));
    }
    lo = p == 0 ? x[p] : lo.cwiseMin(x[p]);
    hi = p == 0 ? x[p] : hi.cwiseMax(x[p]);
  }
  lo_ = lo;
  const double max_cells = 4.0 * n + 64;
  for (;;) {
    double total = 1;
    for (int d = 0; d < 3; ++d) {
      n_[d] = d < dim ? static_cast<Index>(std::floor((hi[d] - lo[d]) / h_)) + 1 : 1;
      total *= n_[d];
    }
    if (total <= max_cells) break;
    h_ *= 1.26;
  }
  const Index nc = n_[0] * n_[1] * n_[2];
  start_.assign(static_cast<std::size_t>(nc) + 1, 0);
  cell_.resize(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (Index p = 0; p < n; ++p) {
    Index c[3];
    coords(x[p], c);
    cell_[p] = linear(c[0], c[1], c[2]);
  }
  for (Index p = 0; p < n; ++p) ++start_[cell_[p] + 1];
  for (Index c = 0; c < nc; ++c) start_[c + 1] += start_[c];
  order_.resize(static_cast<std::size_t>(n));
  std::vector<Index> fill(start_.begin(), start_.end() - 1);
  for (Index p = 0; p < n; ++p) order_[fill[cell_[p]]++] = p;
}

}  // namespace frazil::particles
