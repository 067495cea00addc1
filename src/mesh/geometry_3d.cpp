// 3D mesh geometry: polygonal faces and polyhedral cells.
//
// Face f with points p_0..p_{n-1} and geometric centre c = mean(p_i) is the fan of triangles
// T_i = (c, p_i, p_{i+1}); a triangle face is itself. Each T_i has area vector
// a_i = 1/2 (p_i - c) x (p_{i+1} - c) and centroid (c + p_i + p_{i+1}) / 3;
//   S_f = sum_i a_i,   x_f = sum_i |a_i| x_i / sum_i |a_i|.
// Cell c with apex x_a = mean of its face centroids is the union of the tetrahedra
// (x_a, c_f, p_i, p_{i+1}) over the fan triangles of its faces (outward oriented):
//   V_t = 1/3 a_i . (c_f - x_a),   x_t = (x_a + c_f + p_i + p_{i+1}) / 4,
//   V = sum V_t,   x_c = sum V_t x_t / V.
// This is exact (to round-off) for the polyhedron bounded by the fan triangles: exact for
// planar faces, and watertight for non-planar ones because neighbours share the same fan.
// Same decomposition as OpenFOAM's primitiveMesh (face centres/areas, cell centres/volumes),
// but with tetrahedra per fan triangle instead of one pyramid per face.

#include "mesh/mesh.hpp"

namespace frazil::mesh {

namespace {

// Geometric centre of face f's points (for triangles, the centroid).
inline Vec3 face_centre(const std::vector<Vec3>& pts, std::span<const Index> fp) {
  Vec3 c = Vec3::Zero();
  for (Index p : fp) c += pts[p];
  return c / static_cast<Real>(fp.size());
}

}  // namespace

void Mesh::compute_geometry_3d() {
  const Index nf = n_faces();
  const Index nc = n_cells();
  face_centroid_.resize(static_cast<std::size_t>(nf));
  face_area_vector_.resize(static_cast<std::size_t>(nf));
  face_area_.resize(static_cast<std::size_t>(nf));

#pragma omp parallel for schedule(static)
  for (Index f = 0; f < nf; ++f) {
    const auto fp = face_points(f);
    if (fp.size() == 3) {
      const Vec3& a = points_[fp[0]];
      const Vec3& b = points_[fp[1]];
      const Vec3& c = points_[fp[2]];
      face_area_vector_[f] = 0.5 * (b - a).cross(c - a);
      face_centroid_[f] = (a + b + c) / 3.0;
    } else {
      const Vec3 c = face_centre(points_, fp);
      Vec3 s = Vec3::Zero();
      Vec3 moment = Vec3::Zero();
      Real weight = 0.0;
      const std::size_t n = fp.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = points_[fp[i]];
        const Vec3& q = points_[fp[(i + 1) % n]];
        const Vec3 a = 0.5 * (p - c).cross(q - c);
        const Real w = a.norm();
        s += a;
        moment += w * (c + p + q);
        weight += w;
      }
      face_area_vector_[f] = s;
      face_centroid_[f] = weight > 0.0 ? Vec3(moment / (3.0 * weight)) : c;
    }
    face_area_[f] = face_area_vector_[f].norm();
  }

#pragma omp parallel for schedule(static)
  for (Index cell = 0; cell < nc; ++cell) {
    const auto faces = cell_faces(cell);
    Vec3 apex = Vec3::Zero();
    for (Index f : faces) apex += face_centroid_[f];
    apex /= static_cast<Real>(faces.size());
    Real volume = 0.0;
    Vec3 moment = Vec3::Zero();
    for (Index f : faces) {
      const Real sign = owner_[f] == cell ? 1.0 : -1.0;
      const auto fp = face_points(f);
      const std::size_t n = fp.size();
      if (n == 3) {
        const Vec3& a = points_[fp[0]];
        const Vec3& b = points_[fp[1]];
        const Vec3& c = points_[fp[2]];
        const Real v = sign * face_area_vector_[f].dot(a - apex) / 3.0;
        volume += v;
        moment += v * (apex + a + b + c);
        continue;
      }
      const Vec3 c = face_centre(points_, fp);
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = points_[fp[i]];
        const Vec3& q = points_[fp[(i + 1) % n]];
        const Vec3 a = 0.5 * (p - c).cross(q - c);
        const Real v = sign * a.dot(c - apex) / 3.0;
        volume += v;
        moment += v * (apex + c + p + q);
      }
    }
    cell_volume_[cell] = volume;
    cell_centroid_[cell] = volume != 0.0 ? Vec3(moment / (4.0 * volume)) : apex;
  }
}

}  // namespace frazil::mesh
