#pragma once
// Closest point of a point x on a mesh face, edges and vertices included (the face as the
// particles see it; mesh_boundary_faces.hpp):
//   segment [a, b]: a + t (b - a), t = (x - a).(b - a) / |b - a|^2 clamped to [0, 1];
//   triangle (a, b, c): the Voronoi-region test of Ericson, Real-Time Collision Detection
//     (2005) §5.1.5: vertex, edge or interior region from the signs of the barycentric
//     numerators, then the projection onto that feature;
//   polygon: a 2-point face is a segment (2D), a 3-point face a triangle, a larger one the fan
//     of triangles (c, p_i, p_i+1) about its mean point c, the same fan the mesh's geometry uses
//     (src/mesh/geometry_3d.cpp), so the surface is exactly the mesh's, planar or not.
// Pure functions of their arguments.

#include <span>

#include "core/types.hpp"

namespace frazil::coupling {

Vec3 closest_point_on_segment(const Vec3& x, const Vec3& a, const Vec3& b);
Vec3 closest_point_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);
// points: the face's points in order (2 in 2D, >= 3 in 3D).
Vec3 closest_point_on_face(const Vec3& x, std::span<const Vec3> points);

}  // namespace frazil::coupling
