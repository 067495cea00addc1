#pragma once
// Contact candidates within the detection distance delta (method.md §3.4 step 2):
// particle pairs with gap D < delta from the cell grid, and particle-boundary candidates
// (planes; optional general faces). Default delta = max(2 dt v_max, 0.05 r_min): no pair
// outside the list can touch during the step.

#include <span>
#include <vector>

#include "particles/boundary.hpp"
#include "particles/neighbour/cell_grid.hpp"
#include "particles/particle_store.hpp"

namespace frazil::particles {

struct ContactCandidates {
  std::vector<Index> pair_i, pair_j;  // store indices, pairs listed once
  std::vector<Real> pair_gap;         // D_c at t^n
  std::vector<Vec3> pair_normal;      // e_c = (x_j - x_i)/|x_j - x_i|
  std::vector<BoundaryContact> boundary;
  void clear();
  Index n_pairs() const { return static_cast<Index>(pair_i.size()); }
};

// Pairs with D < delta. `skip[p]` (may be empty) excludes particles (escaped); pairs of two
// fixed particles are kept out by the assembly, not here.
void find_pair_candidates(const CellGrid& grid, std::span<const Vec3> x,
                          std::span<const Real> radius, Real delta, ContactCandidates& out);

// Particle-plane candidates with D < delta for planes that block the particle
// (block, stick, sieve with d >= cut). `counted_outside` receives the number of particles
// whose centre lies behind a blocking plane (outside the domain): they get no row.
void find_plane_candidates(std::span<const Plane> planes, std::span<const Vec3> x,
                           std::span<const Real> radius, std::span<const ParticleState> state,
                           Real delta, ContactCandidates& out, Index& counted_outside);

}  // namespace frazil::particles
