#pragma once
// The face of a face zone nearest to a point: the face that holds the zone's closest point to
// x, i.e. the face on which x projects. The distance to a face is exact: to its closest point
// (closest_point.hpp: the segment in 2D, the mesh's triangle fan in 3D). For a flat zone the
// nearest face is the one containing the foot of x on the plane (|x - y|^2 = h^2 + in-plane
// distance^2).
//
// Search: a kd-tree over the face centroids gives a first face g at distance d_g; the nearest
// face lies within d_g + R of x by its centroid (R the largest distance from a face centroid to
// its points, a bound on how far a face's points are from its centroid), so the faces with
// centroids in that ball are the only candidates, and the exact distances decide. Ties go to
// the lower slot (position in the zone's face list).

#include <span>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"
#include "mls/point_index.hpp"

namespace frazil::coupling {

class ZoneFaceLocator {
 public:
  // faces: the zone's face ids (non-empty; InputError otherwise). The mesh must outlive it.
  ZoneFaceLocator(const mesh::Mesh& mesh, std::span<const Index> faces);
  ZoneFaceLocator(ZoneFaceLocator&&) noexcept = default;
  ZoneFaceLocator(const ZoneFaceLocator&) = delete;
  ZoneFaceLocator& operator=(const ZoneFaceLocator&) = delete;

  // Slot (position in `faces`) of the face nearest to x.
  Index nearest(const Vec3& x) const;
  // Squared distance from x to the face in `slot`.
  Real distance2(Index slot, const Vec3& x) const;

 private:
  const mesh::Mesh* mesh_;
  std::vector<Index> faces_;
  std::vector<Vec3> centroids_;  // the kd-tree's points
  Real reach_ = 0;               // R: max distance from a face centroid to its points
  mls::PointIndex index_;
};

}  // namespace frazil::coupling
