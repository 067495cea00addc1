// Per-face mesh quality (OpenFOAM primitiveMeshCheck definitions).
//   non-orthogonality: angle between d and S_f, d = x_N - x_P (internal faces) or x_f - x_P
//                      (boundary faces), in radians;
//   skewness:          |x_f - x_i| / |d| with x_i = x_P + d ((x_f - x_P).n / d.n) the point where
//                      the line of centres crosses the face plane (internal faces); on boundary
//                      faces x_i = x_P + n ((x_f - x_P).n), the foot of the normal from x_P.
// The summary (mesh_quality / quality_summary) collects min/max volume, max and mean
// non-orthogonality and max skewness for the log and `frazil mesh`.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mesh/describe.hpp"
#include "mesh/mesh.hpp"

namespace frazil::mesh {

void Mesh::compute_quality() {
  const Index nf = n_faces();
  const Index ni = n_internal_faces();
  non_orthogonality_.assign(static_cast<std::size_t>(nf), 0.0);
  skewness_.assign(static_cast<std::size_t>(nf), 0.0);
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < nf; ++f) {
    const Vec3& xp = cell_centroid_[owner_[f]];
    const Vec3& xf = face_centroid_[f];
    const Vec3 n = face_area_vector_[f] / face_area_[f];
    const Vec3 d = f < ni ? Vec3(cell_centroid_[neighbour_[f]] - xp) : Vec3(xf - xp);
    const Real dn = d.dot(n);
    const Real dd = d.norm();
    non_orthogonality_[f] = std::acos(std::clamp(dn / dd, -1.0, 1.0));
    Vec3 xi;
    if (f < ni) {
      xi = xp + d * ((xf - xp).dot(n) / dn);
    } else {
      xi = xp + n * (xf - xp).dot(n);
    }
    skewness_[f] = (xf - xi).norm() / dd;
  }
  total_volume_ = 0.0;
  for (Real v : cell_volume_) total_volume_ += v;
}

MeshQuality mesh_quality(const Mesh& m) {
  MeshQuality q;
  q.min_volume = m.n_cells() > 0 ? m.cell_volume(0) : 0.0;
  q.max_volume = q.min_volume;
  for (Index c = 0; c < m.n_cells(); ++c) {
    q.min_volume = std::min(q.min_volume, m.cell_volume(c));
    q.max_volume = std::max(q.max_volume, m.cell_volume(c));
  }
  Real sum = 0.0;
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Real a = m.non_orthogonality(f);
    if (f < m.n_internal_faces()) {
      sum += a;
      if (a > q.max_non_orthogonality) {
        q.max_non_orthogonality = a;
        q.worst_non_orthogonal_face = f;
      }
    }
    if (m.skewness(f) > q.max_skewness) {
      q.max_skewness = m.skewness(f);
      q.worst_skew_face = f;
    }
  }
  q.mean_non_orthogonality = m.n_internal_faces() > 0 ? sum / m.n_internal_faces() : 0.0;
  return q;
}

std::string quality_summary(const Mesh& m) {
  const MeshQuality q = mesh_quality(m);
  constexpr Real kDeg = 180.0 / 3.14159265358979323846;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "cell %s min %.6g max %.6g (ratio %.3g); non-orthogonality max %.3g deg "
                "(face %d) mean %.3g deg; skewness max %.3g (face %d)",
                m.dim() == 2 ? "area" : "volume", q.min_volume, q.max_volume,
                q.min_volume > 0 ? q.max_volume / q.min_volume : 0.0,
                q.max_non_orthogonality * kDeg, static_cast<int>(q.worst_non_orthogonal_face),
                q.mean_non_orthogonality * kDeg, q.max_skewness,
                static_cast<int>(q.worst_skew_face));
  return buf;
}

}  // namespace frazil::mesh
