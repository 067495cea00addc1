#pragma once
// Test helpers for mesh_gmsh: sums over patches and zones, edge lengths, sagitta bound.

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.hpp"

namespace frazil::mesh_gmsh::testing {

inline Real patch_area(const mesh::Mesh& m, const std::string& name) {
  const mesh::Patch* p = m.find_patch(name);
  Real a = 0.0;
  if (p == nullptr) return -1.0;
  for (Index f = p->start; f < p->start + p->size; ++f) a += m.face_area(f);
  return a;
}

inline Real zone_area(const mesh::Mesh& m, const mesh::FaceZone& z) {
  Real a = 0.0;
  for (Index f : z.faces) a += m.face_area(f);
  return a;
}

// Longest edge of the faces [begin, end) (3D faces; in 2D the face itself is the edge).
template <class Faces>
Real longest_edge(const mesh::Mesh& m, const Faces& faces) {
  Real e = 0.0;
  for (Index f : faces) {
    const auto fp = m.face_points(f);
    for (std::size_t k = 0; k < fp.size(); ++k) {
      const Vec3& a = m.points()[fp[k]];
      const Vec3& b = m.points()[fp[(k + 1) % fp.size()]];
      e = std::max(e, (b - a).norm());
    }
  }
  return e;
}

inline std::vector<Index> patch_faces(const mesh::Mesh& m, const std::string& name) {
  std::vector<Index> out;
  const mesh::Patch* p = m.find_patch(name);
  for (Index f = p->start; f < p->start + p->size; ++f) out.push_back(f);
  return out;
}

// Sagitta of a chord of length c in a circle of radius R: the largest distance between the
// chord and the arc, R - sqrt(R^2 - c^2/4).
inline Real sagitta(Real radius, Real chord) {
  return radius - std::sqrt(radius * radius - 0.25 * chord * chord);
}

// Upper bound of the volume between the cylinder of radius R around the x axis and the wall
// triangles `faces` inscribed in it. Seen along the axis, a triangle is a polygon inscribed in
// the circle whose chords are no longer than its longest edge e_f, so it lies within
// s_f = sagitta(R, e_f) of the cylinder (radially); its radial projection onto the cylinder has
// area <= A_f R / (R - s_f). Gap volume <= sum_f s_f A_f R / (R - s_f).
template <class Faces>
Real cylinder_gap_bound(const mesh::Mesh& m, const Faces& faces, Real radius) {
  Real bound = 0.0;
  for (Index f : faces) {
    const Real s = sagitta(radius, longest_edge(m, std::vector<Index>{f}));
    bound += s * m.face_area(f) * radius / (radius - s);
  }
  return bound;
}

// Upper bound of the area between a disk of radius R and the polygon of the faces `faces`
// inscribed in it: the rim edges (edges used by one face only) are chords c; each circular
// segment lies in the c x sagitta(R, c) rectangle on its chord.
template <class Faces>
Real disk_gap_bound(const mesh::Mesh& m, const Faces& faces, Real radius) {
  std::map<std::pair<Index, Index>, int> uses;
  for (Index f : faces) {
    const auto fp = m.face_points(f);
    for (std::size_t k = 0; k < fp.size(); ++k) {
      const Index a = fp[k], b = fp[(k + 1) % fp.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  Real bound = 0.0;
  for (const auto& [edge, n] : uses) {
    if (n != 1) continue;
    const Real c = (m.points()[edge.second] - m.points()[edge.first]).norm();
    bound += c * sagitta(radius, c);
  }
  return bound;
}

}  // namespace frazil::mesh_gmsh::testing
