// Plane cut of a 3D cell mesh (see plane_cut.hpp).

#include "render/plane_cut.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "core/error.hpp"

namespace frazil::render {

CutPlane CutPlane::normal_to_axis(int axis, const Vec3& origin, int u_axis) {
  if (axis < 0 || axis > 2) throw InputError("cut plane: axis must be 0, 1 or 2");
  static const char* kNames[] = {"x", "y", "z"};
  int a = (axis + 1) % 3;
  int b = (axis + 2) % 3;
  if (u_axis == b) std::swap(a, b);
  CutPlane p;
  p.origin = origin;
  p.normal = Vec3::Zero();
  p.normal[axis] = 1.0;
  p.u = Vec3::Zero();
  p.u[a] = 1.0;
  p.v = Vec3::Zero();
  p.v[b] = 1.0;
  if (p.u.cross(p.v).dot(p.normal) < 0.0) p.normal = -p.normal;
  p.u_label = kNames[a];
  p.v_label = kNames[b];
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s = %.4g m", kNames[axis], origin[axis]);
  p.description = buf;
  return p;
}

std::vector<std::array<double, 2>> convex_hull(std::vector<std::array<double, 2>> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  const auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                        const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

PlaneCut cut_cells(std::span<const Vec3> points, std::span<const std::int64_t> connectivity,
                   std::span<const std::int64_t> offsets, const CutPlane& plane) {
  PlaneCut out;
  std::vector<double> d;
  std::vector<std::array<double, 2>> corners;
  std::int64_t begin = 0;
  for (std::size_t c = 0; c < offsets.size(); ++c) {
    const std::int64_t end = offsets[c];
    const std::span<const std::int64_t> ids = connectivity.subspan(
        static_cast<std::size_t>(begin), static_cast<std::size_t>(end - begin));
    begin = end;
    if (ids.size() < 4) continue;
    d.resize(ids.size());
    bool below = false, above = false;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      d[i] = plane.distance(points[static_cast<std::size_t>(ids[i])]);
      (d[i] < 0.0 ? below : above) = true;
    }
    if (!below || !above) continue;
    corners.clear();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      for (std::size_t j = i + 1; j < ids.size(); ++j) {
        if ((d[i] < 0.0) == (d[j] < 0.0)) continue;
        const Vec3& a = points[static_cast<std::size_t>(ids[i])];
        const Vec3& b = points[static_cast<std::size_t>(ids[j])];
        const double t = d[i] / (d[i] - d[j]);
        const Vec3 x = a + t * (b - a);
        corners.push_back(plane.project(x));
      }
    }
    const std::vector<std::array<double, 2>> hull = convex_hull(corners);
    if (hull.size() < 3) continue;
    out.polygons.add_polygon(hull);
    out.cell.push_back(static_cast<Index>(c));
  }
  return out;
}

}  // namespace frazil::render
