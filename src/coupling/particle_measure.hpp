#pragma once
// Particle measures and quadrature over a particle (method.md §4.1–4.2, §4.7).
//
// 2D particles are disks for geometry (measure = area pi r^2, what the solid fraction counts)
// and spheres for dynamics (V = 4/3 pi r^3); a 2D particle stands for a cylinder of depth
// 4r/3, so its force per unit depth on the 2D fluid is F * 3/(4 r) (depth_factor).
// The envelope measure is used for alpha and the closures; the ice measure (1 - eps_p) times
// the envelope for ppm and ice mass (§4.7).
//
// Quadrature: n points with equal weights covering the disk/ball uniformly —
//   2D: Vogel (sunflower) spiral, point k at radius r sqrt((k + 1/2)/n), angle k * golden angle;
//   3D: n_s shells of equal volume (radius r cbrt((i + 1/2)/n_s)) times a Fibonacci sphere of
//       n/n_s directions, rotated by the golden angle from shell to shell.
// Weights sum to 1 exactly (fractions of the particle measure).

#include <algorithm>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace frazil::coupling {

inline constexpr Real kPi = 3.14159265358979323846;

// Geometric measure: disk area (2D) or ball volume (3D).
inline Real particle_measure(Real r, int dim) {
  return dim == 2 ? kPi * r * r : Real(4) / 3 * kPi * r * r * r;
}
// Force per unit depth factor: 3/(4r) in 2D, 1 in 3D.
inline Real depth_factor(Real r, int dim) {
  return dim == 2 ? 3 / (4 * r) : Real(1);
}

// The size class of radius r over increasing edges e_0 < ... < e_n: the k with e_k <= r <
// e_k+1, the last class closed (r = e_n is in it); -1 outside [e_0, e_n] or without 2 edges.
inline Index size_class(std::span<const Real> edges, Real r) {
  if (edges.size() < 2 || r < edges.front() || r > edges.back()) return -1;
  const auto up = std::upper_bound(edges.begin(), edges.end(), r);  // first edge > r
  return std::min<Index>(static_cast<Index>(up - edges.begin()) - 1,
                         static_cast<Index>(edges.size()) - 2);
}

// Offsets of the quadrature points for a unit radius (z = 0 in 2D); weights are 1/n each.
std::vector<Vec3> unit_particle_quadrature(int dim, int n_points);

}  // namespace frazil::coupling
