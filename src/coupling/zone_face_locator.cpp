#include "coupling/zone_face_locator.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "coupling/closest_point.hpp"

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
  std::vector<Vec3> points;
  points.reserve(pts.size());
  for (const Index p : pts) points.push_back(mesh_->points()[p]);
  return (x - closest_point_on_face(x, points)).squaredNorm();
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
