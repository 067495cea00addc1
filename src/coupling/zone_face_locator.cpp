#include "coupling/zone_face_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace frazil::coupling {

namespace {

std::vector<Vec3> face_centroids(const mesh::Mesh& mesh, std::span<const Index> faces) {
  if (faces.empty()) throw InputError("zone face locator: the zone has no faces");
  std::vector<Vec3> c;
  c.reserve(faces.size());
  for (const Index f : faces) c.push_back(mesh.face_centroid(f));
  return c;
}

}  // namespace

Real point_segment_distance2(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const Real len2 = ab.squaredNorm();
  const Real t = len2 > 0 ? std::clamp((x - a).dot(ab) / len2, Real(0), Real(1)) : Real(0);
  return (x - (a + t * ab)).squaredNorm();
}

Real point_triangle_distance2(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Ericson §5.1.5: the Voronoi region of x among the triangle's vertices, edges and face.
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const Real d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();  // vertex a
  const Vec3 bp = x - b;
  const Real d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();  // vertex b
  const Real vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {  // edge ab
    const Real v = d1 / (d1 - d3);
    return (x - (a + v * ab)).squaredNorm();
  }
  const Vec3 cp = x - c;
  const Real d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();  // vertex c
  const Real vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {  // edge ac
    const Real w = d2 / (d2 - d6);
    return (x - (a + w * ac)).squaredNorm();
  }
  const Real va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {  // edge bc
    const Real w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (x - (b + w * (c - b))).squaredNorm();
  }
  const Real denom = 1 / (va + vb + vc);  // inside the face
  const Real v = vb * denom, w = vc * denom;
  return (x - (a + v * ab + w * ac)).squaredNorm();
}

ZoneFaceLocator::ZoneFaceLocator(const mesh::Mesh& mesh, std::span<const Index> faces)
    : mesh_(&mesh),
      faces_(faces.begin(), faces.end()),
      centroids_(face_centroids(mesh, faces)),
      index_(mesh.dim(), centroids_) {
  for (std::size_t k = 0; k < faces_.size(); ++k)
    for (const Index p : mesh.face_points(faces_[k]))
      reach_ = std::max(reach_, (mesh.points()[p] - centroids_[k]).norm());
}

Real ZoneFaceLocator::distance2(Index slot, const Vec3& x) const {
  const auto pts = mesh_->face_points(faces_[slot]);
  const auto& xs = mesh_->points();
  if (mesh_->dim() == 2) return point_segment_distance2(x, xs[pts[0]], xs[pts[1]]);
  Vec3 centre = Vec3::Zero();
  for (const Index p : pts) centre += xs[p];
  centre /= static_cast<Real>(pts.size());
  Real best = std::numeric_limits<Real>::infinity();
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec3& a = xs[pts[k]];
    const Vec3& b = xs[pts[(k + 1) % pts.size()]];
    best = std::min(best, point_triangle_distance2(x, centre, a, b));
  }
  return best;
}

Index ZoneFaceLocator::nearest(const Vec3& x) const {
  Index first = kInvalidIndex;
  Real first_d2 = 0;
  index_.knn(x, 1, &first, &first_d2);
  const Real first_face_d2 = distance2(first, x);
  const Real d = std::sqrt(first_face_d2);
  std::vector<Index> candidates;
  // A little slack so that round-off in the tree's distances cannot drop the true nearest face.
  const Real radius = (d + reach_) * (1 + 1e-12);
  index_.within(x, radius, candidates);
  Index best = first;
  Real best_d2 = first_face_d2;
  for (const Index s : candidates) {
    const Real d2 = distance2(s, x);
    if (d2 < best_d2 || (d2 == best_d2 && s < best)) {
      best = s;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace frazil::coupling
