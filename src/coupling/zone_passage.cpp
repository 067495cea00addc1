#include "coupling/zone_passage.hpp"

#include <limits>

#include "core/error.hpp"
#include "coupling/particle_measure.hpp"

namespace frazil::coupling {

namespace {

// Whether the segment a -> b, which changes side of the plane through x0 with normal n, meets
// the triangle (p0, p1, p2) of that plane: the crossing point inside it, edges included.
bool meets_triangle(const Vec3& a, const Vec3& b, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                    const Vec3& n) {
  const Real da = (a - p0).dot(n), db = (b - p0).dot(n);
  const Vec3 x = a + (b - a) * (da / (da - db));
  const Vec3 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
  const Real s0 = e0.cross(x - p0).dot(n), s1 = e1.cross(x - p1).dot(n),
             s2 = e2.cross(x - p2).dot(n);
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
}

}  // namespace

ZonePassage::ZonePassage(const mesh::Mesh& mesh, std::vector<Index> faces,
                         std::vector<int> upstream_sign, Real ice_density,
                         std::vector<Real> class_edges)
    : mesh_(&mesh),
      faces_(std::move(faces)),
      ice_density_(ice_density),
      edges_(std::move(class_edges)) {
  if (faces_.empty() || upstream_sign.size() != faces_.size())
    throw InputError("zone passage: the zone needs faces, each with its upstream side");
  if (edges_.size() == 1) throw InputError("zone passage: size classes need at least 2 edges");
  for (std::size_t k = 1; k < edges_.size(); ++k)
    if (!(edges_[k] > edges_[k - 1]))
      throw InputError("zone passage: the size class edges must increase strictly");
  if (!edges_.empty()) {
    totals_.passed_by_class.assign(edges_.size() - 1, 0);
    totals_.passed_mass_by_class.assign(edges_.size() - 1, 0.0);
  }
  lo_ = Vec3::Constant(std::numeric_limits<Real>::max());
  hi_ = -lo_;
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const Index f = faces_[k];
    const Vec3 s = mesh.face_area_vector(f);
    downstream_.push_back(upstream_sign[k] * s / s.norm());
    for (const Index p : mesh.face_points(f)) {
      lo_ = lo_.cwiseMin(mesh.points()[p]);
      hi_ = hi_.cwiseMax(mesh.points()[p]);
    }
  }
  if (mesh.dim() == 2) {  // a 2D face is a segment of z = 0: its box gets the z of any particle
    lo_.z() = -std::numeric_limits<Real>::max();
    hi_.z() = std::numeric_limits<Real>::max();
  }
}

int ZonePassage::crossing(std::size_t k, const Vec3& a, const Vec3& b) const {
  const Index f = faces_[k];
  const Vec3& n = downstream_[k];
  const Vec3 c = mesh_->face_centroid(f);
  const Real da = (a - c).dot(n), db = (b - c).dot(n);
  // Sides: below the plane (< 0) is upstream, on it or above downstream.
  const bool up_a = da < 0, up_b = db < 0;
  if (up_a == up_b) return 0;
  const auto pts = mesh_->face_points(f);
  const auto& xyz = mesh_->points();
  if (mesh_->dim() == 2) {
    // The crossing point on the face's line, within the segment.
    const Vec3 x = a + (b - a) * (da / (da - db));
    const Vec3 p0 = xyz[pts[0]], p1 = xyz[pts[1]];
    const Vec3 t = p1 - p0;
    const Real u = (x - p0).dot(t) / t.squaredNorm();
    if (u < 0 || u > 1) return 0;
  } else {
    bool hit = false;
    for (std::size_t i = 1; i + 1 < pts.size() && !hit; ++i)
      hit = meets_triangle(a, b, xyz[pts[0]], xyz[pts[i]], xyz[pts[i + 1]], n);
    if (!hit) return 0;
  }
  return up_a ? 1 : -1;
}

void ZonePassage::restore(const ZonePassageTotals& totals) {
  const std::size_t n = edges_.empty() ? 0 : edges_.size() - 1;
  if (totals.passed_by_class.size() != n || totals.passed_mass_by_class.size() != n)
    throw InputError("zone passage: " + std::to_string(totals.passed_by_class.size()) +
                     " size classes restored for " + std::to_string(n));
  totals_ = totals;
}

void ZonePassage::remember(const particles::ParticleStore& store) {
  before_.clear();
  const auto id = store.id();
  const auto x = store.position();
  for (Index p = 0; p < store.size(); ++p) before_.emplace(id[p], x[p]);
}

void ZonePassage::count(const particles::ParticleStore& store) {
  const auto id = store.id();
  const auto x = store.position();
  const auto r = store.radius();
  const auto eps = store.porosity();
  const int dim = mesh_->dim();
  for (Index p = 0; p < store.size(); ++p) {
    const auto it = before_.find(id[p]);
    if (it == before_.end()) continue;
    const Vec3& a = it->second;
    const Vec3& b = x[p];
    const Vec3 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    if ((hi.array() < lo_.array()).any() || (lo.array() > hi_.array()).any()) continue;
    int net = 0;
    for (std::size_t k = 0; k < faces_.size() && net == 0; ++k) net = crossing(k, a, b);
    if (net == 0) continue;
    const Real mass = (1 - eps[p]) * ice_density_ * particle_measure(r[p], dim);
    if (net > 0) {
      ++totals_.passed;
      totals_.passed_mass += mass;
      if (const Index k = size_class(edges_, r[p]); k >= 0) {
        ++totals_.passed_by_class[static_cast<std::size_t>(k)];
        totals_.passed_mass_by_class[static_cast<std::size_t>(k)] += mass;
      }
    } else {
      ++totals_.returned;
      totals_.returned_mass += mass;
    }
  }
}

}  // namespace frazil::coupling
