#pragma once
// The cut of a 3D cell mesh by a plane, as 2D polygons in the plane's own coordinates, so that
// a 3D run's fields are drawn with the 2D map figures (field_map.hpp): one polygon per cell the
// plane crosses, carrying that cell's value.
//
// The plane is n·(x − o) = 0, n a unit normal and o a point on it, with in-plane unit axes u, v
// (u × v = n): a point x maps to ((x − o)·u, (x − o)·v). For each convex cell (tetrahedron,
// hexahedron, wedge, pyramid, convex polyhedron) the signed distances d_i = n·(x_i − o) of its
// vertices are classified as below (d < 0) or above (d ≥ 0); a cell with vertices on both sides is
// crossed, and its cut polygon is the convex hull of the points where the segments joining a
// below and an above vertex meet the plane, x_i + d_i / (d_i − d_j) (x_j − x_i). Taking every
// vertex pair, not only the edges, needs no table of each shape's edges: a diagonal meets the
// plane inside the polygon, which the hull leaves out. A cell face lying in the plane is drawn
// once, by the cell below it. Cells with fewer than 4 vertices (2D cells) are skipped.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "render/field_map.hpp"

namespace frazil::render {

struct CutPlane {
  Vec3 origin{0.0, 0.0, 0.0};
  Vec3 normal{0.0, 0.0, 1.0};
  Vec3 u{1.0, 0.0, 0.0};
  Vec3 v{0.0, 1.0, 0.0};
  std::string u_label = "x";  // axis names for the figure
  std::string v_label = "y";
  std::string description = "z = 0";  // e.g. "z = 0.0125 m", for titles

  // The plane normal to the coordinate axis `axis` (0, 1, 2) through `origin`, with in-plane
  // axes the two other coordinate axes in cyclic order (z: x, y; x: y, z; y: z, x) unless
  // `u_axis` (one of them) says which is horizontal.
  static CutPlane normal_to_axis(int axis, const Vec3& origin, int u_axis = -1);
  double distance(const Vec3& x) const { return normal.dot(x - origin); }
  std::array<double, 2> project(const Vec3& x) const {
    const Vec3 d = x - origin;
    return {d.dot(u), d.dot(v)};
  }
};

struct PlaneCut {
  Polygons2D polygons;      // the cut polygons (second form of Polygons2D: no shared points)
  std::vector<Index> cell;  // the cell each polygon comes from
};

// The cut of the cells given in compressed-row form (cell c has the points
// connectivity[offsets[c − 1] .. offsets[c]), offsets[−1] = 0).
PlaneCut cut_cells(std::span<const Vec3> points, std::span<const std::int64_t> connectivity,
                   std::span<const std::int64_t> offsets, const CutPlane& plane);

// The convex hull of 2D points, counter-clockwise, without repeated or collinear points
// (Andrew's monotone chain).
std::vector<std::array<double, 2>> convex_hull(std::vector<std::array<double, 2>> points);

}  // namespace frazil::render
