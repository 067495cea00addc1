// Face quadrature for reconstruction degree p = 1..3 (method.md §1.8). Weights are fractions of
// the face area (sum to 1 per face), so a face integral is |S_f| sum_g w_g u(x_g).
//   2D edges:      p = 1 midpoint; p = 2, 3 two-point Gauss-Legendre (exact to degree 3).
//   3D triangles:  p = 1 centroid; p = 2 three interior points (2/3, 1/6, 1/6), degree 2
//                  (Strang & Fix 1973); p = 3 six points, degree 4, all weights positive
//                  (Dunavant 1985, rule 4).
//   3D quads:      p = 1 centroid; p = 2 2x2 Gauss on the bilinear map; p = 3 2x2 Gauss on a
//                  parallelogram, 3x3 Gauss otherwise. Deviation from method.md's "2x2 for
//                  p = 3": on a planar non-parallelogram quad the Jacobian of the bilinear map
//                  is linear, so a cubic integrand becomes degree 4 per reference variable and
//                  2x2 Gauss is no longer exact; 3x3 (degree 5) is.
//   3D polygons:   p = 1 centroid; p >= 2 the triangle fan around the face's geometric centre
//                  (as in geometry_3d.cpp), with the triangle rule of degree p on each.

#include <array>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "mesh/mesh.hpp"

namespace frazil::mesh {

namespace {

struct TriRule {
  std::vector<std::array<Real, 3>> bary;  // barycentric coordinates
  std::vector<Real> w;                    // sum to 1
};

const TriRule& triangle_rule(int degree) {
  static const TriRule kDeg1{{{1.0 / 3, 1.0 / 3, 1.0 / 3}}, {1.0}};
  static const TriRule kDeg2{
      {{2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3}},
      {1.0 / 3, 1.0 / 3, 1.0 / 3}};
  static const TriRule kDeg4 = [] {
    const Real a = 0.44594849091596488632, wa = 0.22338158967801146570;
    const Real b = 0.091576213509770743460, wb = 0.10995174365532186764;
    TriRule r;
    r.bary = {{1 - 2 * a, a, a}, {a, 1 - 2 * a, a}, {a, a, 1 - 2 * a},
              {1 - 2 * b, b, b}, {b, 1 - 2 * b, b}, {b, b, 1 - 2 * b}};
    r.w = {wa, wa, wa, wb, wb, wb};
    return r;
  }();
  return degree <= 1 ? kDeg1 : degree == 2 ? kDeg2 : kDeg4;
}

// Gauss-Legendre on [0, 1].
struct LineRule {
  std::vector<Real> t;
  std::vector<Real> w;
};
const LineRule& line_rule(int n) {
  static const LineRule k1{{0.5}, {1.0}};
  static const LineRule k2{{0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)}, {0.5, 0.5}};
  static const LineRule k3{{0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)},
                           {5.0 / 18, 8.0 / 18, 5.0 / 18}};
  return n == 1 ? k1 : n == 2 ? k2 : k3;
}

void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c, Real fraction, int degree,
                  FaceQuadrature& q) {
  const TriRule& r = triangle_rule(degree);
  for (std::size_t g = 0; g < r.w.size(); ++g) {
    q.points.push_back(r.bary[g][0] * a + r.bary[g][1] * b + r.bary[g][2] * c);
    q.weights.push_back(fraction * r.w[g]);
  }
}

void add_quad(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, int degree,
              FaceQuadrature& q) {
  const Real scale = (p2 - p0).norm() + (p3 - p1).norm();
  const bool parallelogram = (p0 - p1 + p2 - p3).norm() <= 1e-12 * scale;
  const LineRule& r = line_rule(degree == 3 && !parallelogram ? 3 : 2);
  const std::size_t first = q.weights.size();
  Real total = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    for (std::size_t j = 0; j < r.t.size(); ++j) {
      const Real u = r.t[i];
      const Real v = r.t[j];
      const Vec3 x = (1 - u) * (1 - v) * p0 + u * (1 - v) * p1 + u * v * p2 + (1 - u) * v * p3;
      const Vec3 dxu = (1 - v) * (p1 - p0) + v * (p2 - p3);
      const Vec3 dxv = (1 - u) * (p3 - p0) + u * (p2 - p1);
      const Real w = r.w[i] * r.w[j] * dxu.cross(dxv).norm();
      q.points.push_back(x);
      q.weights.push_back(w);
      total += w;
    }
  }
  for (std::size_t k = first; k < q.weights.size(); ++k) q.weights[k] /= total;
}

}  // namespace

FaceQuadrature face_quadrature(const Mesh& mesh, int degree) {
  if (degree < 1 || degree > 3) {
    throw InputError("face_quadrature: degree must be 1, 2 or 3, got " + std::to_string(degree));
  }
  FaceQuadrature q;
  const Index nf = mesh.n_faces();
  q.offset.reserve(static_cast<std::size_t>(nf) + 1);
  q.offset.push_back(0);
  const auto& pts = mesh.points();
  for (Index f = 0; f < nf; ++f) {
    const auto fp = mesh.face_points(f);
    if (degree == 1) {
      q.points.push_back(mesh.face_centroid(f));
      q.weights.push_back(1.0);
    } else if (mesh.dim() == 2) {
      const LineRule& r = line_rule(2);
      for (std::size_t g = 0; g < r.t.size(); ++g) {
        q.points.push_back((1 - r.t[g]) * pts[fp[0]] + r.t[g] * pts[fp[1]]);
        q.weights.push_back(r.w[g]);
      }
    } else if (fp.size() == 3) {
      add_triangle(pts[fp[0]], pts[fp[1]], pts[fp[2]], 1.0, degree, q);
    } else if (fp.size() == 4) {
      add_quad(pts[fp[0]], pts[fp[1]], pts[fp[2]], pts[fp[3]], degree, q);
    } else {
      Vec3 c = Vec3::Zero();
      for (Index p : fp) c += pts[p];
      c /= static_cast<Real>(fp.size());
      Real total = 0.0;
      for (std::size_t i = 0; i < fp.size(); ++i) {
        total += (pts[fp[i]] - c).cross(pts[fp[(i + 1) % fp.size()]] - c).norm();
      }
      for (std::size_t i = 0; i < fp.size(); ++i) {
        const Vec3& a = pts[fp[i]];
        const Vec3& b = pts[fp[(i + 1) % fp.size()]];
        add_triangle(c, a, b, (a - c).cross(b - c).norm() / total, degree, q);
      }
    }
    q.offset.push_back(static_cast<Index>(q.points.size()));
  }
  return q;
}

}  // namespace frazil::mesh
