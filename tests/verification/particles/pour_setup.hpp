#pragma once
// Shared set-up for the pour and solver-comparison tests: a box of block planes, particles
// of radii uniform in [150, 250] um (the paper's §2.3) on a jittered lattice above the floor,
// the bulk packing fraction measured by point sampling away from walls and the free surface.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "particles/analytic_fluid.hpp"
#include "particles/particle_system.hpp"

namespace frazil::particles::testing {

inline constexpr Real kRMin = 150e-6, kRMax = 250e-6;

// Box [0, W] x [0, inf) (x [0, W] in z for 3D) with floor and side walls.
inline void add_box(ParticleSystem& sys, Real width, int dim) {
  auto plane = [](Vec3 p, Vec3 n) {
    Plane pl;
    pl.point = p;
    pl.normal = n;
    return pl;
  };
  sys.planes().push_back(plane(Vec3::Zero(), Vec3::UnitY()));
  sys.planes().push_back(plane(Vec3::Zero(), Vec3::UnitX()));
  sys.planes().push_back(plane(Vec3(width, 0, 0), -Vec3::UnitX()));
  if (dim == 3) {
    sys.planes().push_back(plane(Vec3::Zero(), Vec3::UnitZ()));
    sys.planes().push_back(plane(Vec3(0, 0, width), -Vec3::UnitZ()));
  }
}

// n particles on a lattice of spacing 2 r_max + gap, filled row by row from the floor.
inline void add_lattice(ParticleSystem& sys, int n, Real width, int dim, unsigned seed, Real rho_p,
                        Real gap = 60e-6) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> rad(kRMin, kRMax), jit(-0.5, 0.5);
  const Real s = 2 * kRMax + gap;
  const int per_row = static_cast<int>(std::floor(width / s));
  const int per_layer = dim == 3 ? per_row * per_row : per_row;
  for (int k = 0; k < n; ++k) {
    const int layer = k / per_layer, in = k % per_layer;
    const int ix = in % per_row, iz = in / per_row;
    Vec3 x((ix + 0.5) * s + 0.4 * gap * jit(rng), (layer + 0.5) * s,
           dim == 3 ? (iz + 0.5) * s + 0.4 * gap * jit(rng) : 0.0);
    const Vec3 v(0.02 * jit(rng), 0.0, dim == 3 ? 0.02 * jit(rng) : 0.0);
    sys.store().add_with_density(x, v, rad(rng), rho_p);
  }
}

// Packing (area in 2D, volume in 3D) fraction in the box [lo, hi] by point sampling.
inline Real packing_fraction(const ParticleStore& s, Vec3 lo, Vec3 hi, int dim, int samples) {
  const auto x = s.position();
  const auto r = s.radius();
  long inside = 0, total = 0;
  const int nz = dim == 3 ? samples : 1;
  for (int a = 0; a < samples; ++a)
    for (int b = 0; b < samples; ++b)
      for (int c = 0; c < nz; ++c) {
        const Vec3 p(lo.x() + (a + 0.5) / samples * (hi.x() - lo.x()),
                     lo.y() + (b + 0.5) / samples * (hi.y() - lo.y()),
                     dim == 3 ? lo.z() + (c + 0.5) / nz * (hi.z() - lo.z()) : 0.0);
        ++total;
        for (std::size_t q = 0; q < x.size(); ++q)
          if ((x[q] - p).squaredNorm() < r[q] * r[q]) {
            ++inside;
            break;
          }
      }
  return static_cast<Real>(inside) / static_cast<Real>(total);
}

inline Real max_speed(const ParticleStore& s) {
  Real m = 0;
  for (const Vec3& v : s.velocity()) m = std::max(m, v.norm());
  return m;
}

inline Real mean_speed(const ParticleStore& s) {
  Real m = 0;
  for (const Vec3& v : s.velocity()) m += v.norm();
  return s.empty() ? 0 : m / s.size();
}

}  // namespace frazil::particles::testing
