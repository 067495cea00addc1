// Closest point on segments, triangles and fans of triangles (closest_point.hpp).

#include "coupling/closest_point.hpp"

#include <algorithm>

namespace frazil::coupling {

Vec3 closest_point_on_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const Real len2 = ab.squaredNorm();
  if (len2 == 0) return a;
  const Real t = std::clamp((x - a).dot(ab) / len2, Real{0}, Real{1});
  return a + t * ab;
}

Vec3 closest_point_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 ax = x - a;
  const Real d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0 && d2 <= 0) return a;  // vertex region a
  const Vec3 bx = x - b;
  const Real d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0 && d4 <= d3) return b;  // vertex region b
  const Real vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;  // edge ab
  const Vec3 cx = x - c;
  const Real d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0 && d5 <= d6) return c;  // vertex region c
  const Real vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;  // edge ac
  const Real va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)  // edge bc
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const Real sum = va + vb + vc;
  if (!(sum > 0)) {  // degenerate (zero-area) triangle: the nearest of its edges
    const Vec3 candidates[3] = {closest_point_on_segment(x, a, b),
                                closest_point_on_segment(x, b, c),
                                closest_point_on_segment(x, c, a)};
    const Vec3* best = &candidates[0];
    for (const Vec3& q : candidates)
      if ((x - q).squaredNorm() < (x - *best).squaredNorm()) best = &q;
    return *best;
  }
  return a + (vb / sum) * ab + (vc / sum) * ac;  // interior: barycentric (u, v, w)
}

Vec3 closest_point_on_face(const Vec3& x, std::span<const Vec3> points) {
  const std::size_t n = points.size();
  if (n == 1) return points[0];
  if (n == 2) return closest_point_on_segment(x, points[0], points[1]);
  if (n == 3) return closest_point_on_triangle(x, points[0], points[1], points[2]);
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : points) centre += p;
  centre /= static_cast<Real>(n);
  Vec3 best = centre;
  Real best_d2 = (x - centre).squaredNorm();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = closest_point_on_triangle(x, centre, points[i], points[(i + 1) % n]);
    const Real d2 = (x - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

}  // namespace frazil::coupling
