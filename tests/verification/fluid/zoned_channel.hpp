// Meshes with several face zones for the porous jump zone and valve tests
// (test_porous_jump_zones, test_valve): a 2D channel from mesh::make_channel_2d with zones chosen
// by their faces' centroids.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace frazil::fluid {

// Internal faces whose centroid x satisfies `where`.
inline std::vector<Index> internal_faces_where(const mesh::Mesh& m,
                                               const std::function<bool(const Vec3&)>& where) {
  std::vector<Index> faces;
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    if (where(m.face_centroid(f))) faces.push_back(f);
  }
  return faces;
}

// The vertical internal faces on the grid line x = x0 (to 1e-9 of the channel's length), with
// centroid y in (y_lo, y_hi).
inline std::vector<Index> faces_on_line_x(const mesh::Mesh& m, double x0, double y_lo = -1e300,
                                          double y_hi = 1e300) {
  return internal_faces_where(m, [&](const Vec3& c) {
    return std::abs(c.x() - x0) < 1e-9 && c.y() > y_lo && c.y() < y_hi;
  });
}

// The same mesh with `zones` added to its own.
inline mesh::Mesh with_zones(const mesh::Mesh& m, const std::vector<mesh::FaceZone>& zones) {
  std::vector<std::vector<Index>> faces;
  std::vector<Index> owner, neighbour;
  for (Index f = 0; f < m.n_faces(); ++f) {
    const auto fp = m.face_points(f);
    faces.emplace_back(fp.begin(), fp.end());
    owner.push_back(m.owner(f));
    if (f < m.n_internal_faces()) neighbour.push_back(m.neighbour(f));
  }
  std::vector<mesh::FaceZone> all = m.face_zones();
  all.insert(all.end(), zones.begin(), zones.end());
  return mesh::Mesh::from_topology(m.dim(), m.points(), std::move(faces), std::move(owner),
                                   std::move(neighbour), m.patches(), std::move(all));
}

}  // namespace frazil::fluid
