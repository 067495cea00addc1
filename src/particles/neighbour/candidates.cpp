#include "particles/neighbour/candidates.hpp"

#include "particles/parallel.hpp"

#include <omp.h>

namespace frazil::particles {

void ContactCandidates::clear() {
  pair_i.clear();
  pair_j.clear();
  pair_gap.clear();
  pair_normal.clear();
  boundary.clear();
}

void find_pair_candidates(const CellGrid& grid, std::span<const Vec3> x,
                          std::span<const Real> radius, Real delta, ContactCandidates& out) {
  struct Local {
    std::vector<Index> i, j;
    std::vector<Real> gap;
    std::vector<Vec3> normal;
  };
  const auto& order = grid.order();
  const auto& start = grid.cell_start();
  const auto n = static_cast<Index>(order.size());
  const Index* ext = grid.extent();
  const int dz = grid.dim() == 3 ? 1 : 0;
  std::vector<Local> local(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel if (n > kParallelMin)
  {
    Local& mine = local[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (Index s = 0; s < n; ++s) {
      const Index i = order[s];
      Index c[3];
      grid.coords(x[i], c);
      for (Index cz = c[2] - dz; cz <= c[2] + dz; ++cz) {
        if (cz < 0 || cz >= ext[2]) continue;
        for (Index cy = c[1] - 1; cy <= c[1] + 1; ++cy) {
          if (cy < 0 || cy >= ext[1]) continue;
          for (Index cx = c[0] - 1; cx <= c[0] + 1; ++cx) {
            if (cx < 0 || cx >= ext[0]) continue;
            const Index cell = grid.linear(cx, cy, cz);
            for (Index t = start[cell]; t < start[cell + 1]; ++t) {
              const Index j = order[t];
              if (j <= i) continue;
              const Vec3 d = x[j] - x[i];
              const Real dist = d.norm();
              const Real gap = dist - radius[i] - radius[j];
              if (gap >= delta) continue;
              mine.i.push_back(i);
              mine.j.push_back(j);
              mine.gap.push_back(gap);
              mine.normal.push_back(dist > 0 ? Vec3(d / dist) : Vec3(Vec3::UnitX()));
            }
          }
        }
      }
    }
  }
  for (const Local& l : local) {
    out.pair_i.insert(out.pair_i.end(), l.i.begin(), l.i.end());
    out.pair_j.insert(out.pair_j.end(), l.j.begin(), l.j.end());
    out.pair_gap.insert(out.pair_gap.end(), l.gap.begin(), l.gap.end());
    out.pair_normal.insert(out.pair_normal.end(), l.normal.begin(), l.normal.end());
  }
}

void find_plane_candidates(std::span<const Plane> planes, std::span<const Vec3> x,
                           std::span<const Real> radius, std::span<const ParticleState> state,
                           Real delta, ContactCandidates& out, Index& counted_outside) {
  counted_outside = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    if (state[p] != ParticleState::free) continue;
    bool outside = false;
    for (std::size_t w = 0; w < planes.size(); ++w) {
      const Plane& pl = planes[w];
      if (!plane_blocks(pl, 2 * radius[p])) continue;
      const Real dist = plane_distance(pl, x[p]);
      if (dist < 0) {  // centre behind a blocking plane: outside the domain
        if (pl.interaction != PlaneInteraction::sieve) outside = true;
        continue;
      }
      const Real gap = dist - radius[p];
      if (gap >= delta) continue;
      BoundaryContact bc;
      bc.particle = static_cast<Index>(p);
      bc.plane = static_cast<Index>(w);
      bc.normal = pl.normal;
      bc.gap = gap;
      bc.interaction = pl.interaction;
      out.boundary.push_back(bc);
    }
    if (outside) ++counted_outside;
  }
}

}  // namespace frazil::particles
