#pragma once
// Convergence-study helpers for the fluid verification tests (method.md §1.12):
// volume-weighted L2 norms against exact cell averages, h = (sum V / N)^(1/d), and the
// least-squares slope of log E against log h over the finest meshes.

#include <cmath>
#include <functional>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid::testing {

// Cell average of f over a 2D polygonal cell: fan triangulation from the centroid and the
// 7-point degree-5 Dunavant rule on each triangle. 3D cells: centroid value (second order).
inline Real cell_average(const mesh::Mesh& m, Index c, const std::function<Real(const Vec3&)>& f) {
  if (m.dim() != 2) return f(m.cell_centroid(c));
  static const Real a1 = 0.059715871789770, b1 = 0.470142064105115;
  static const Real a2 = 0.797426985353087, b2 = 0.101286507323456;
  static const Real w0 = 0.225, w1 = 0.132394152788506, w2 = 0.125939180544827;
  const Real bary[7][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3},
                           {a1, b1, b1},
                           {b1, a1, b1},
                           {b1, b1, a1},
                           {a2, b2, b2},
                           {b2, a2, b2},
                           {b2, b2, a2}};
  const Real wts[7] = {w0, w1, w1, w1, w2, w2, w2};
  const auto pts = m.cell_points(c);
  const Vec3& xc = m.cell_centroid(c);
  Real sum = 0.0, area = 0.0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec3& p1 = m.points()[pts[k]];
    const Vec3& p2 = m.points()[pts[(k + 1) % pts.size()]];
    const Real a = 0.5 * std::abs((p1 - xc).cross(p2 - xc).z());
    Real s = 0.0;
    for (int q = 0; q < 7; ++q)
      s += wts[q] * f(bary[q][0] * xc + bary[q][1] * p1 + bary[q][2] * p2);
    sum += a * s;
    area += a;
  }
  return sum / area;
}

// Volume-weighted L2 norm of (numerical - exact); with remove_mean both means are subtracted.
inline Real l2_error(const mesh::Mesh& m, const std::vector<Real>& num,
                     const std::vector<Real>& exact, bool remove_mean = false) {
  Real vol = 0.0, mn = 0.0, me = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    vol += m.cell_volume(c);
    mn += num[c] * m.cell_volume(c);
    me += exact[c] * m.cell_volume(c);
  }
  const Real shift = remove_mean ? (mn - me) / vol : 0.0;
  Real s = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Real e = num[c] - exact[c] - shift;
    s += e * e * m.cell_volume(c);
  }
  return std::sqrt(s / vol);
}

inline Real mesh_size(const mesh::Mesh& m) {
  return std::pow(m.total_volume() / m.n_cells(), 1.0 / m.dim());
}

// Least-squares slope of log(e) vs log(h) over the last `finest` entries.
inline Real fitted_order(const std::vector<Real>& h, const std::vector<Real>& e, int finest = 3) {
  const std::size_t n = h.size(), k0 = n - static_cast<std::size_t>(finest);
  Real sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = k0; k < n; ++k) {
    const Real x = std::log(h[k]), y = std::log(e[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const Real m = static_cast<Real>(finest);
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace frazil::fluid::testing
