// Patches and face zones replaced by planes for the particles (collapse_to_plane.hpp).

#include "coupling/collapse_to_plane.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "fluid/flat_patch.hpp"

namespace frazil::coupling {

namespace {

Real angle_between(const Vec3& u, const Vec3& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// Unit mean normal of a flat set of faces (area vectors oriented like the first face's), or
// nullopt if the faces are not flat by fluid::flat_patch's test.
std::optional<Vec3> flat_mean_normal(const mesh::Mesh& mesh, std::span<const Index> faces) {
  const Vec3& s0 = mesh.face_area_vector(faces[0]);
  Vec3 sum = Vec3::Zero(), centroid = Vec3::Zero();
  Real area = 0;
  for (const Index f : faces) {
    const Vec3& s = mesh.face_area_vector(f);
    sum += s.dot(s0) < 0 ? Vec3(-s) : s;
    area += mesh.face_area(f);
    centroid += mesh.face_area(f) * mesh.face_centroid(f);
  }
  if (!(sum.norm() > 1e-12 * area)) return std::nullopt;
  centroid /= area;
  const Vec3 n = sum / sum.norm();
  Real radius = 0, off_plane = 0;
  for (const Index f : faces) {
    const Vec3& s = mesh.face_area_vector(f);
    if (angle_between(s.dot(s0) < 0 ? Vec3(-s) : s, n) > kFlatZoneAngle) return std::nullopt;
    for (const Index q : mesh.face_points(f)) {
      const Vec3 d = mesh.points()[q] - centroid;
      radius = std::max(radius, d.norm());
      off_plane = std::max(off_plane, std::abs(d.dot(n)));
    }
  }
  if (off_plane > kFlatZoneAngle * 2 * radius) return std::nullopt;
  return n;
}

particles::Plane plane_of(const Vec3& point, const Vec3& normal) {
  particles::Plane p;
  p.point = point;
  p.normal = snap_to_axis(normal);
  return p;
}

}  // namespace

Real collapse_tolerance(const mesh::Mesh& mesh) {
  Eigen::AlignedBox<Real, 3> box;
  for (const Vec3& p : mesh.points()) box.extend(p);
  return mesh.points().empty() ? 0 : kCollapseTolerance * box.diagonal().norm();
}

Vec3 snap_to_axis(const Vec3& n) {
  for (int axis = 0; axis < 3; ++axis) {
    for (const Real sign : {1.0, -1.0}) {
      const Vec3 e = sign * Vec3::Unit(axis);
      if ((n - e).norm() <= kAxisSnap) return e;
    }
  }
  return n;
}

std::optional<particles::Plane> patch_as_plane(const mesh::Mesh& mesh, const mesh::Patch& patch,
                                               Real tol) {
  if (patch.size == 0) return std::nullopt;
  Vec3 outward;
  try {
    outward = fluid::flat_patch(mesh, patch.name, "particle boundaries").normal;
  } catch (const InputError&) {
    return std::nullopt;  // not flat: it stays faces
  }
  const particles::Plane plane = plane_of(mesh.face_centroid(patch.start), -outward);
  for (const Vec3& x : mesh.points())
    if (particles::plane_distance(plane, x) < -tol) return std::nullopt;
  return plane;
}

std::optional<particles::Plane> zone_as_plane(const mesh::Mesh& mesh, std::span<const Index> faces,
                                              const Vec3& particles_side, Real tol) {
  if (faces.empty()) return std::nullopt;
  const std::optional<Vec3> mean = flat_mean_normal(mesh, faces);
  if (!mean) return std::nullopt;
  const Vec3& point = mesh.face_centroid(faces[0]);
  const Real side = (particles_side - point).dot(*mean);
  if (!(std::abs(side) > tol)) return std::nullopt;
  const particles::Plane plane = plane_of(point, side > 0 ? *mean : Vec3(-*mean));
  const auto& x = mesh.points();
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    bool below = false, above = false;
    for (const Index q : mesh.cell_points(c)) {
      const Real d = particles::plane_distance(plane, x[q]);
      below = below || d < -tol;
      above = above || d > tol;
    }
    if (below && above) return std::nullopt;  // the plane cuts this cell
  }
  std::vector<unsigned char> in_zone(static_cast<std::size_t>(mesh.n_faces()), 0);
  for (const Index f : faces) in_zone[f] = 1;
  for (Index f = 0; f < mesh.n_faces(); ++f) {
    if (in_zone[f]) continue;
    const auto fp = mesh.face_points(f);
    const bool in_plane = std::all_of(fp.begin(), fp.end(), [&](Index q) {
      return std::abs(particles::plane_distance(plane, x[q])) <= tol;
    });
    if (in_plane) return std::nullopt;  // the plane would block there too
  }
  return plane;
}

}  // namespace frazil::coupling
