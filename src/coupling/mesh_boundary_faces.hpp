#pragma once
// Mesh faces as obstacles and exits for the particles (particles/boundary.hpp
// BoundaryFaces; docs/notes/coupled-any-mesh.md): the boundary faces of patches and the
// internal faces of face zones that no plane replaces (particle_boundaries.hpp).
//
// Contact with a face: c = the closest point of the particle's centre x on the face, edges and
// vertices included (closest_point.hpp: a segment in 2D, the mesh's triangle fan in 3D);
//   normal n = (x - c) / |x - c|,   gap D = |x - c| - r.
// find_contacts emits a row (BoundaryContact with face = the mesh face id) for every face with
// D < delta that blocks the particle (block, stick, sieve with d >= cut; escape faces never
// block). Zone faces block from both sides: n points to whichever side the centre is on.
// Rows that say nothing new are left out, so that a meshed flat wall acts as its plane:
//   - the same c (within kSamePoint x the mesh's bounding-box diagonal) and the same n on
//     several faces (a centre over a shared edge or vertex): one row (a stick face before a
//     block face before a sieve face, then the lowest face id);
//   - a face lying wholly on or behind the plane of a nearer face over whose interior the
//     centre lies (that row is the exact half-space of its plane) and that acts at least as
//     strongly (stick < block < sieve): any move the plane row allows keeps the centre at
//     least r from that face too. Without this, the edge of a coplanar neighbour face would
//     give a row whose linearisation is stricter than the wall and kicks a particle sliding
//     across the edge. Faces at a concave corner (each in front of the others' planes) keep
//     one row each, with their different normals.
//
// Inside or outside: near a boundary face, the centre is outside the domain when it lies on
// the outer side (along the outward area vector S_f) of its nearest face and, if that nearest
// point is an edge or vertex shared with other faces at the same distance, of every one of
// them. (Testing one face of a convex edge would call "outside" a particle inside a re-entrant
// corner; testing all of them keeps a baffle's two coincident faces from doing so.)
//   - A particle outside a blocking boundary face within r + delta gets no rows and is
//     counted (find_contacts with `outside`), as planes do with particles behind them.
//   - mark_escaped marks escaped a free particle outside its nearest escape face within
//     r_max (the largest radius) of its centre.
// Both searches use a FaceBoxGrid over the faces' bounding boxes, queried with the particle's
// box grown by r + delta (r_max for escape): O(particles + faces).

#include <span>
#include <vector>

#include "core/types.hpp"
#include "coupling/face_box_grid.hpp"
#include "mesh/mesh.hpp"
#include "particles/boundary.hpp"

namespace frazil::coupling {

// Faces that act alike on the particles: one patch or face zone.
struct BoundaryFaceSet {
  std::vector<Index> faces;  // mesh face ids; escape sets hold boundary faces only
  particles::PlaneInteraction interaction = particles::PlaneInteraction::block;
  Real cut_diameter = 0;  // sieve only, m
};

class MeshBoundaryFaces final : public particles::BoundaryFaces {
 public:
  static constexpr Real kSamePoint = 1e-12;  // of the mesh's bounding-box diagonal
  static constexpr Real kSameNormal = 1e-9;  // |n_a - n_b| of two rows kept as one

  // InputError if a face id is out of range, listed twice, an escape face is internal, or a
  // sieve's cut diameter is negative.
  MeshBoundaryFaces(const mesh::Mesh& mesh, std::span<const BoundaryFaceSet> sets);

  void find_contacts(std::span<const Vec3> x, std::span<const Real> radius, Real delta,
                     std::vector<particles::BoundaryContact>& out) const override;
  // The same; `outside` receives the number of particles whose centre lies outside a blocking
  // boundary face within r + delta (they get no rows).
  void find_contacts(std::span<const Vec3> x, std::span<const Real> radius, Real delta,
                     std::vector<particles::BoundaryContact>& out, Index& outside) const;
  Index mark_escaped(std::span<const Vec3> x, std::span<const Real> radius,
                     std::span<particles::ParticleState> state) const override;

  // A sieve's cut diameter changed during the run (a by-pass valve's faces: 0 while shut, they
  // stop every particle; infinite while open, they stop none). mesh_faces: faces of sieve sets;
  // InputError for a face that is not one.
  void set_cut_diameter(std::span<const Index> mesh_faces, Real cut);

  Index n_faces() const { return static_cast<Index>(face_.size()); }
  std::span<const Index> faces() const { return face_; }  // mesh face ids, in set order
  // Closest point of x on the k-th face (k < n_faces()).
  Vec3 closest_point(Index k, const Vec3& x) const;

 private:
  struct Hit {
    Index k;      // local face index
    Vec3 point;   // closest point
    Vec3 normal;  // unit, from the point towards the centre
    Real distance;
  };
  // The faces of `grid` within `range` of x, with their closest points.
  void hits_within(const FaceBoxGrid& grid, const std::vector<Index>& local, const Vec3& x,
                   Real range, std::vector<Index>& scratch, std::vector<Hit>& hits) const;
  // The row is the half-space of its face's plane (the centre lies over the face's interior).
  bool is_plane_row(const Hit& h) const;
  // Every point of face k lies on or behind the plane of `plane_row` (seen from the centre).
  bool lies_behind(Index k, const Hit& plane_row) const;
  // True if x is outside by the nearest-feature test above, over the hits that pass `use`.
  template <class Use>
  bool outside_of(std::span<const Hit> hits, const Vec3& x, Use use) const;

  std::vector<Index> face_;  // mesh face id per local face
  std::vector<particles::PlaneInteraction> interaction_;
  std::vector<Real> cut_;
  std::vector<unsigned char> boundary_;  // 1 for a boundary face (has an outside)
  std::vector<Vec3> outward_;            // unit S_f
  std::vector<Index> point_offset_;      // CSR: points of face k
  std::vector<Vec3> point_;
  std::vector<Index> obstacle_, exit_;  // local faces that may block, that let escape
  FaceBoxGrid obstacle_grid_, exit_grid_;
  Real same_point_ = 0;  // m
};

}  // namespace frazil::coupling
