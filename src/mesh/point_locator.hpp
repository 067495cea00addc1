#pragma once
// Point location: which cell of a mesh contains a point (particle tracking, probes).
//
// Algorithm (as in OpenFOAM's meshSearch / particle tracking and the "visibility walk" of
// Devillers, Pion & Teillaud 2002):
//   1. first guess: the cell whose centroid is nearest (kd-tree over centroids, nanoflann);
//   2. exact test: a point is inside a convex cell with planar faces when it lies on the inner
//      side of every face plane, (x - x_f) . n_out <= tol (tol = 1e-9 h_cell, so points exactly
//      on a face belong to both cells); cells that are not convex or have warped faces use the
//      generalised winding number of their fan triangulation (edge angles in 2D, triangle solid
//      angles in 3D, Van Oosterom & Strackee 1983) instead, inside if >= 1/2;
//   3. walk: from the current cell step across the face whose plane is most violated until the
//      exact test holds. A walk that reaches a boundary face, or takes too many steps, falls
//      back to the exact test on the k nearest-centroid cells; if none contains the point it is
//      outside the domain (kInvalidIndex).
// A PointLocator keeps a reference to its mesh: the mesh must outlive it. Queries are const and
// thread-safe.

#include <memory>

#include "mesh/mesh.hpp"

namespace frazil::mesh {

class PointLocator {
 public:
  explicit PointLocator(const Mesh& mesh);
  ~PointLocator();
  PointLocator(PointLocator&&) noexcept;
  PointLocator& operator=(PointLocator&&) noexcept;
  PointLocator(const PointLocator&) = delete;
  PointLocator& operator=(const PointLocator&) = delete;

  // Cell containing x (kd-tree guess + walk), or kInvalidIndex if x is outside the domain.
  Index locate(const Vec3& x) const;
  // Same, walking from hint_cell (the cell x was in before it moved); falls back to the tree.
  // If x is outside and exit_face is given, *exit_face is the boundary face the walk left the
  // domain through (kInvalidIndex if the walk did not reach one).
  Index locate_from(const Vec3& x, Index hint_cell, Index* exit_face = nullptr) const;
  // Tree-only path: the exact test on the k nearest-centroid cells, nearest first (no walk).
  Index locate_by_tree(const Vec3& x) const;
  // Exact point-in-cell test (see the header comment); true on the cell's faces.
  bool contains(Index cell, const Vec3& x) const;
  // Nearest cell centroid (the kd-tree's first guess).
  Index nearest_cell(const Vec3& x) const;

  const Mesh& mesh() const { return *mesh_; }

 private:
  Index walk(const Vec3& x, Index start, Index* exit_face) const;
  bool winding_inside(Index cell, const Vec3& x) const;
  struct Tree;
  const Mesh* mesh_;
  std::unique_ptr<Tree> tree_;
  std::vector<char> plane_test_;  // 1: convex with planar faces, the face-plane test is exact
  std::vector<Real> tol_;         // per cell, 1e-9 * V^(1/dim)
  Index max_steps_ = 0;
};

}  // namespace frazil::mesh
