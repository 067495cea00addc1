// 2D mesh geometry: edges and polygons (z = 0).
//
// Edge f = (p0, p1) has its owner on the left; centroid = midpoint, area vector
// S_f = (dy, -dx, 0) with (dx, dy) = p1 - p0, so |S_f| is the edge length and S_f points out of
// the owner. Each cell's directed edges (p0 -> p1 for owned faces, p1 -> p0 for neighbour faces)
// are chained into its counter-clockwise vertex loop. Area and centroid by the shoelace formula
// relative to the first vertex (to limit round-off far from the origin):
//   A = 1/2 sum_i (r_i x r_{i+1}),  x_c = x_0 + 1/(6A) sum_i (r_i + r_{i+1}) (r_i x r_{i+1}),
// r_i = x_i - x_0. Exact for any simple polygon, convex or not.

#include <string>

#include "core/error.hpp"
#include "mesh/mesh.hpp"

namespace frazil::mesh {

void Mesh::compute_geometry_2d() {
  const Index nf = n_faces();
  const Index nc = n_cells();
  face_centroid_.resize(static_cast<std::size_t>(nf));
  face_area_vector_.resize(static_cast<std::size_t>(nf));
  face_area_.resize(static_cast<std::size_t>(nf));
  for (Index f = 0; f < nf; ++f) {
    const Vec3& a = points_[face_point_[face_offset_[f]]];
    const Vec3& b = points_[face_point_[face_offset_[f] + 1]];
    face_centroid_[f] = 0.5 * (a + b);
    face_area_vector_[f] = Vec3(b.y() - a.y(), a.x() - b.x(), 0.0);
    face_area_[f] = face_area_vector_[f].norm();
  }

  cell_point_offset_ = cell_face_offset_;  // a polygon has as many vertices as edges
  cell_point_.assign(cell_face_.size(), kInvalidIndex);
  std::vector<Index> from;
  std::vector<Index> to;
  for (Index c = 0; c < nc; ++c) {
    const auto faces = cell_faces(c);
    const std::size_t k = faces.size();
    from.resize(k);
    to.resize(k);
    for (std::size_t i = 0; i < k; ++i) {
      const Index f = faces[i];
      const Index p0 = face_point_[face_offset_[f]];
      const Index p1 = face_point_[face_offset_[f] + 1];
      const bool owned = owner_[f] == c;
      from[i] = owned ? p0 : p1;
      to[i] = owned ? p1 : p0;
    }
    // Chain: start at edge 0, repeatedly find the edge that starts where the last one ended.
    Index* loop = cell_point_.data() + cell_point_offset_[c];
    std::size_t current = 0;
    for (std::size_t step = 0; step < k; ++step) {
      loop[step] = from[current];
      std::size_t next = k;
      for (std::size_t j = 0; j < k; ++j) {
        if (from[j] == to[current]) {
          if (next != k) {
            throw InputError("mesh: cell " + std::to_string(c) + " is not a simple polygon: " +
                             "point " + std::to_string(from[j]) + " starts two of its edges");
          }
          next = j;
        }
      }
      if (next == k) {
        throw InputError("mesh: cell " + std::to_string(c) + " is open or has an inconsistently " +
                         "oriented face: no edge starts at point " + std::to_string(to[current]) +
                         " (face " + std::to_string(faces[current]) + ")");
      }
      if (next == 0 && step + 1 != k) {
        throw InputError("mesh: cell " + std::to_string(c) + " is open: its edges form more " +
                         "than one loop (loop closes after " + std::to_string(step + 1) + " of " +
                         std::to_string(k) + " edges)");
      }
      current = next;
    }
    if (current != 0) {
      throw InputError("mesh: cell " + std::to_string(c) + " is open: its edges do not close " +
                       "into one loop");
    }
    // Shoelace relative to the first vertex.
    const Vec3& x0 = points_[loop[0]];
    Real area2 = 0.0;
    Vec3 moment = Vec3::Zero();
    for (std::size_t i = 1; i + 1 < k; ++i) {
      const Vec3 r1 = points_[loop[i]] - x0;
      const Vec3 r2 = points_[loop[i + 1]] - x0;
      const Real cross = r1.x() * r2.y() - r1.y() * r2.x();
      area2 += cross;
      moment += cross * (r1 + r2);
    }
    const Real area = 0.5 * area2;
    cell_volume_[c] = area;
    cell_centroid_[c] = area2 != 0.0 ? Vec3(x0 + moment / (3.0 * area2)) : x0;
    cell_centroid_[c].z() = 0.0;
  }
}

}  // namespace frazil::mesh
