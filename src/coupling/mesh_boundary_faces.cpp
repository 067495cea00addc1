// Mesh faces as particle obstacles and exits (mesh_boundary_faces.hpp).

#include "coupling/mesh_boundary_faces.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "coupling/closest_point.hpp"

namespace frazil::coupling {

namespace {

using particles::PlaneInteraction;

bool blocks(PlaneInteraction kind, Real cut, Real diameter) {
  return kind == PlaneInteraction::block || kind == PlaneInteraction::stick ||
         (kind == PlaneInteraction::sieve && diameter >= cut);
}

// Which of two rows at the same point is kept: capture wins over blocking, blocking over a
// sieve (whose passing depends on the size).
int keep_rank(PlaneInteraction kind) {
  switch (kind) {
    case PlaneInteraction::stick:
      return 0;
    case PlaneInteraction::block:
      return 1;
    default:
      return 2;
  }
}

Real bounding_diagonal(const mesh::Mesh& mesh) {
  Box3 box;
  for (const Vec3& p : mesh.points()) box.extend(p);
  return mesh.points().empty() ? 0 : box.diagonal().norm();
}

}  // namespace

MeshBoundaryFaces::MeshBoundaryFaces(const mesh::Mesh& mesh,
                                     std::span<const BoundaryFaceSet> sets) {
  same_point_ = kSamePoint * bounding_diagonal(mesh);
  std::vector<unsigned char> seen(static_cast<std::size_t>(mesh.n_faces()), 0);
  point_offset_.push_back(0);
  std::vector<Box3> obstacle_boxes, exit_boxes;
  for (const BoundaryFaceSet& set : sets) {
    if (set.interaction == PlaneInteraction::sieve && !(set.cut_diameter >= 0)) {
      throw InputError("particle boundary faces: a sieve's cut diameter must be >= 0, got " +
                       std::to_string(set.cut_diameter));
    }
    for (const Index f : set.faces) {
      if (f < 0 || f >= mesh.n_faces()) {
        throw InputError("particle boundary faces: face " + std::to_string(f) +
                         " is not a face of the mesh (" + std::to_string(mesh.n_faces()) +
                         " faces)");
      }
      if (seen[f]) {
        throw InputError("particle boundary faces: face " + std::to_string(f) + " is listed twice");
      }
      seen[f] = 1;
      const bool boundary = mesh.is_boundary_face(f);
      if (set.interaction == PlaneInteraction::escape && !boundary) {
        throw InputError("particle boundary faces: face " + std::to_string(f) +
                         " is an internal face and cannot let particles escape");
      }
      const Index k = static_cast<Index>(face_.size());
      face_.push_back(f);
      interaction_.push_back(set.interaction);
      cut_.push_back(set.cut_diameter);
      boundary_.push_back(boundary ? 1 : 0);
      const Vec3& s = mesh.face_area_vector(f);
      outward_.push_back(s.norm() > 0 ? Vec3(s / s.norm()) : Vec3(Vec3::Zero()));
      Box3 box;
      for (const Index q : mesh.face_points(f)) {
        point_.push_back(mesh.points()[q]);
        box.extend(mesh.points()[q]);
      }
      point_offset_.push_back(static_cast<Index>(point_.size()));
      if (set.interaction == PlaneInteraction::escape) {
        exit_.push_back(k);
        exit_boxes.push_back(box);
      } else {
        obstacle_.push_back(k);
        obstacle_boxes.push_back(box);
      }
    }
  }
  obstacle_grid_ = FaceBoxGrid(obstacle_boxes);
  exit_grid_ = FaceBoxGrid(exit_boxes);
}

Vec3 MeshBoundaryFaces::closest_point(Index k, const Vec3& x) const {
  const std::span<const Vec3> points(
      point_.data() + point_offset_[k],
      static_cast<std::size_t>(point_offset_[k + 1] - point_offset_[k]));
  return closest_point_on_face(x, points);
}

void MeshBoundaryFaces::hits_within(const FaceBoxGrid& grid, const std::vector<Index>& local,
                                    const Vec3& x, Real range, std::vector<Index>& scratch,
                                    std::vector<Hit>& hits) const {
  hits.clear();
  const Vec3 grow = Vec3::Constant(range);
  grid.query(Box3(x - grow, x + grow), scratch);
  for (const Index g : scratch) {
    const Index k = local[g];
    const Vec3 c = closest_point(k, x);
    const Real d = (x - c).norm();
    if (!(d < range)) continue;
    // A centre on the face has no direction to it: take the face's own (into the domain for
    // a boundary face).
    const Vec3 n = d > 0 ? Vec3((x - c) / d) : Vec3(boundary_[k] ? -outward_[k] : outward_[k]);
    hits.push_back({k, c, n, d});
  }
}

bool MeshBoundaryFaces::is_plane_row(const Hit& h) const {
  const Vec3& s = outward_[h.k];
  return (h.normal - s).norm() <= kSameNormal || (h.normal + s).norm() <= kSameNormal;
}

bool MeshBoundaryFaces::lies_behind(Index k, const Hit& plane_row) const {
  for (Index q = point_offset_[k]; q < point_offset_[k + 1]; ++q)
    if ((point_[q] - plane_row.point).dot(plane_row.normal) > same_point_) return false;
  return true;
}

template <class Use>
bool MeshBoundaryFaces::outside_of(std::span<const Hit> hits, const Vec3& x, Use use) const {
  const Hit* nearest = nullptr;
  for (const Hit& h : hits)
    if (use(h) && (nearest == nullptr || h.distance < nearest->distance)) nearest = &h;
  if (nearest == nullptr) return false;
  for (const Hit& h : hits) {
    if (!use(h) || (h.point - nearest->point).norm() > same_point_) continue;
    if (!((x - h.point).dot(outward_[h.k]) > 0)) return false;
  }
  return true;
}

void MeshBoundaryFaces::find_contacts(std::span<const Vec3> x, std::span<const Real> radius,
                                      Real delta,
                                      std::vector<particles::BoundaryContact>& out) const {
  Index outside = 0;
  find_contacts(x, radius, delta, out, outside);
}

void MeshBoundaryFaces::find_contacts(std::span<const Vec3> x, std::span<const Real> radius,
                                      Real delta, std::vector<particles::BoundaryContact>& out,
                                      Index& outside) const {
  outside = 0;
  std::vector<Index> scratch;
  std::vector<Hit> hits, unique, kept;
  for (std::size_t p = 0; p < x.size(); ++p) {
    const Real r = radius[p];
    hits_within(obstacle_grid_, obstacle_, x[p], r + delta, scratch, hits);
    if (hits.empty()) continue;
    const bool behind_wall = outside_of(hits, x[p], [&](const Hit& h) {
      return boundary_[h.k] && interaction_[h.k] != PlaneInteraction::sieve;
    });
    if (behind_wall) {
      ++outside;
      continue;
    }
    std::erase_if(hits, [&](const Hit& h) {
      return !blocks(interaction_[h.k], cut_[h.k], 2 * r) || !(h.distance - r < delta);
    });
    // One row per point: the same closest point and normal on several faces (a shared edge
    // or vertex) is one constraint; capture before blocking before sieving, then lowest id.
    std::sort(hits.begin(), hits.end(), [&](const Hit& a, const Hit& b) {
      const int ra = keep_rank(interaction_[a.k]), rb = keep_rank(interaction_[b.k]);
      return ra != rb ? ra < rb : face_[a.k] < face_[b.k];
    });
    unique.clear();
    for (const Hit& h : hits) {
      const bool same_as_kept = std::any_of(unique.begin(), unique.end(), [&](const Hit& o) {
        return (h.point - o.point).norm() <= same_point_ &&
               (h.normal - o.normal).norm() <= kSameNormal;
      });
      if (!same_as_kept) unique.push_back(h);
    }
    // Rows implied by a nearer plane row dropped (only a nearer face can imply a farther one).
    std::sort(unique.begin(), unique.end(), [&](const Hit& a, const Hit& b) {
      if (a.distance != b.distance) return a.distance < b.distance;
      const int ra = keep_rank(interaction_[a.k]), rb = keep_rank(interaction_[b.k]);
      return ra != rb ? ra < rb : face_[a.k] < face_[b.k];
    });
    kept.clear();
    for (const Hit& h : unique) {
      const bool implied = std::any_of(kept.begin(), kept.end(), [&](const Hit& n) {
        return keep_rank(interaction_[n.k]) <= keep_rank(interaction_[h.k]) && is_plane_row(n) &&
               lies_behind(h.k, n);
      });
      if (!implied) kept.push_back(h);
    }
    std::sort(kept.begin(), kept.end(),
              [&](const Hit& a, const Hit& b) { return face_[a.k] < face_[b.k]; });
    for (const Hit& h : kept) {
      particles::BoundaryContact bc;
      bc.particle = static_cast<Index>(p);
      bc.face = face_[h.k];
      bc.normal = h.normal;
      bc.gap = h.distance - r;
      bc.interaction = interaction_[h.k];
      out.push_back(bc);
    }
  }
}

void MeshBoundaryFaces::set_cut_diameter(std::span<const Index> mesh_faces, Real cut) {
  for (const Index f : mesh_faces) {
    const auto it = std::find(face_.begin(), face_.end(), f);
    const auto k = static_cast<std::size_t>(it - face_.begin());
    if (it == face_.end() || interaction_[k] != PlaneInteraction::sieve)
      throw InputError(fmt::format("boundary faces: face {} is not a sieve face", f));
    cut_[k] = cut;
  }
}

Index MeshBoundaryFaces::mark_escaped(std::span<const Vec3> x, std::span<const Real> radius,
                                      std::span<particles::ParticleState> state) const {
  if (exit_.empty() || x.empty()) return 0;
  const Real r_max = *std::max_element(radius.begin(), radius.end());
  std::vector<Index> scratch;
  std::vector<Hit> hits;
  Index n = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    if (state[p] != particles::ParticleState::free) continue;
    hits_within(exit_grid_, exit_, x[p], r_max, scratch, hits);
    if (outside_of(hits, x[p], [](const Hit&) { return true; })) {
      state[p] = particles::ParticleState::escaped;
      ++n;
    }
  }
  return n;
}

}  // namespace frazil::coupling
