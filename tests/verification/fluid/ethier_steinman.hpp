#pragma once
// Ethier–Steinman exact 3D Navier–Stokes solution (C. R. Ethier, D. A. Steinman, Int. J. Numer.
// Meth. Fluids 19 (1994) 369–375; references.md §3), a = pi/4, d = pi/2, at t = 0:
//   u = -a [e^(ax) sin(ay + dz) + e^(az) cos(ax + dy)]   (v, w by cyclic permutation)
//   p = -(rho a^2/2) [e^(2ax) + e^(2ay) + e^(2az) + 2 sin(ax + dy) cos(az + dx) e^(a(y+z))
//                     + 2 sin(ay + dz) cos(ax + dy) e^(a(z+x)) + 2 sin(az + dx) cos(ay + dz)
//                     e^(a(x+y))]
// The unsteady field is a Beltrami flow: lap u = -d^2 u and rho (u . grad) u = -grad p, so that
// rho du/dt = mu lap u = -mu d^2 u. Steady variant used here: the same U, P solve the steady
// equations rho (U . grad) U = -grad P + mu lap U + f with the body force
//   f = -rho du/dt|_(t=0) = mu d^2 U     [N/m^3]
// (test_manufactured_3d.cpp checks this residual by finite differences before using it).
//
// Also here: exact cell averages on 3D cells (method.md §1.12). The cell is split into tetrahedra
// (apex = cell centroid, base = fan triangles of each face around its mean point, the mesh's own
// decomposition), each integrated with a 3 x 3 x 3 Gauss–Legendre rule on the collapsed cube
// (Duffy / Stroud conical product), exact for polynomials of degree 3 on each tetrahedron: the
// average is then accurate to O(h^4), below the error of every scheme asserted with it.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid::testing {

struct EthierSteinman {
  Real density = 1.0;
  Real viscosity = 1.0;  // dynamic mu
  static constexpr Real kA = std::numbers::pi / 4.0;
  static constexpr Real kD = std::numbers::pi / 2.0;

  Vec3 velocity(const Vec3& x) const {
    const Real a = kA, d = kD;
    return {-a * (std::exp(a * x.x()) * std::sin(a * x.y() + d * x.z()) +
                  std::exp(a * x.z()) * std::cos(a * x.x() + d * x.y())),
            -a * (std::exp(a * x.y()) * std::sin(a * x.z() + d * x.x()) +
                  std::exp(a * x.x()) * std::cos(a * x.y() + d * x.z())),
            -a * (std::exp(a * x.z()) * std::sin(a * x.x() + d * x.y()) +
                  std::exp(a * x.y()) * std::cos(a * x.z() + d * x.x()))};
  }

  Real pressure(const Vec3& x) const {
    const Real a = kA, d = kD;
    const Real px = x.x(), py = x.y(), pz = x.z();
    const Real s =
        std::exp(2 * a * px) + std::exp(2 * a * py) + std::exp(2 * a * pz) +
        2 * std::sin(a * px + d * py) * std::cos(a * pz + d * px) * std::exp(a * (py + pz)) +
        2 * std::sin(a * py + d * pz) * std::cos(a * px + d * py) * std::exp(a * (pz + px)) +
        2 * std::sin(a * pz + d * px) * std::cos(a * py + d * pz) * std::exp(a * (px + py));
    return -density * a * a / 2.0 * s;
  }

  // Body force of the steady variant, f = mu d^2 U [N/m^3].
  Vec3 source(const Vec3& x) const { return viscosity * kD * kD * velocity(x); }
};

// Quadrature points and weights (summing to the cell volume) of a 3D cell; see the header.
struct CellRule {
  std::vector<Vec3> x;
  std::vector<Real> w;
};

inline CellRule cell_rule_3d(const mesh::Mesh& m, Index c) {
  const Real g[3] = {0.5 - std::sqrt(15.0) / 10.0, 0.5, 0.5 + std::sqrt(15.0) / 10.0};
  const Real gw[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  CellRule r;
  const Vec3& apex = m.cell_centroid(c);
  for (const Index f : m.cell_faces(c)) {
    const auto fp = m.face_points(f);
    Vec3 fc = Vec3::Zero();
    for (const Index p : fp) fc += m.points()[p];
    fc /= static_cast<Real>(fp.size());
    for (std::size_t k = 0; k < fp.size(); ++k) {
      const Vec3& p1 = m.points()[fp[k]];
      const Vec3& p2 = m.points()[fp[(k + 1) % fp.size()]];
      const Vec3 e1 = fc - apex, e2 = p1 - apex, e3 = p2 - apex;
      const Real six_v = std::abs(e1.dot(e2.cross(e3)));
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          for (int l = 0; l < 3; ++l) {
            const Real s = g[i], t = g[j], q = g[l];
            const Real l1 = s, l2 = (1 - s) * t, l3 = (1 - s) * (1 - t) * q;
            r.x.push_back(apex + l1 * e1 + l2 * e2 + l3 * e3);
            r.w.push_back(six_v * (1 - s) * (1 - s) * (1 - t) * gw[i] * gw[j] * gw[l]);
          }
        }
      }
    }
  }
  return r;
}

// Exact cell averages of the Ethier–Steinman velocity components and pressure, and the
// cell-averaged body force (f is linear in U: f_avg = mu d^2 U_avg).
struct EthierSteinmanAverages {
  std::array<std::vector<Real>, 3> u;
  std::vector<Real> p;
  Real max_volume_error = 0.0;  // max |sum w - V| / V over the cells (rule sanity check)
};

inline EthierSteinmanAverages cell_averages(const mesh::Mesh& m, const EthierSteinman& es) {
  EthierSteinmanAverages out;
  const auto n = static_cast<std::size_t>(m.n_cells());
  for (auto& v : out.u) v.assign(n, 0.0);
  out.p.assign(n, 0.0);
  for (Index c = 0; c < m.n_cells(); ++c) {
    const CellRule r = cell_rule_3d(m, c);
    Vec3 su = Vec3::Zero();
    Real sp = 0.0, sw = 0.0;
    for (std::size_t q = 0; q < r.x.size(); ++q) {
      su += r.w[q] * es.velocity(r.x[q]);
      sp += r.w[q] * es.pressure(r.x[q]);
      sw += r.w[q];
    }
    for (int i = 0; i < 3; ++i) out.u[i][c] = su[i] / sw;
    out.p[c] = sp / sw;
    out.max_volume_error =
        std::max(out.max_volume_error, std::abs(sw - m.cell_volume(c)) / m.cell_volume(c));
  }
  return out;
}

// Outward normal of the box [-1, 1]^3 at a point x of its surface (not on an edge).
inline Vec3 box_normal(const Vec3& x) {
  int axis = 0;
  x.cwiseAbs().maxCoeff(&axis);
  return (x[axis] > 0 ? 1.0 : -1.0) * Vec3::Unit(axis);
}

// Net volume flux of the exact velocity out of the mesh boundary with the face-centroid rule
// (how FluidSolver evaluates a VelocityProfile): sum_b U(x_b) . S_b.
inline Real net_boundary_flux(const mesh::Mesh& m, const EthierSteinman& es) {
  Real q = 0.0;
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) {
    q += es.velocity(m.face_centroid(f)).dot(m.face_area_vector(f));
  }
  return q;
}

}  // namespace frazil::fluid::testing
