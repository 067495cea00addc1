#pragma once
// Test helpers for mesh_gmsh: sums over patches and zones, edge lengths, sagitta bound.

#include <algorithm>
#include <cmath>
#include <string>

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

}  // namespace frazil::mesh_gmsh::testing
