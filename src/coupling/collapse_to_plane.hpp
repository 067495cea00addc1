#pragma once
// When a patch or face zone may be replaced by an analytic plane for the particles
// (docs/notes/coupled-any-mesh.md, "Collapsing flat patches to planes"). A plane is exact and
// cheap, but it extends without end: it may stand in for the faces only where it touches the
// domain nowhere else.
//   patch_as_plane: the patch is flat (fluid::flat_patch: every face within 1e-3 rad of the
//     mean normal, every point within 1e-3 x its diameter of the mean plane) and every mesh
//     point lies on the plane's inner side within tol: the plane then touches the domain only
//     along the patch. Normal = -(outward mean normal).
//   zone_as_plane: the zone is flat by the same test (face normals oriented like the first
//     face's), the particles' side point lies off the plane by more than tol, no cell has
//     points on both sides beyond tol, and every mesh face lying in the plane (all its points
//     within tol) belongs to the zone: the plane then cuts the domain only along the zone.
//     Normal towards the particles' side.
// Plane point = the centroid of the first face, normal = the unit mean normal snapped to a
// coordinate axis when within kAxisSnap of it, so that an axis-aligned wall gives exactly the
// plane one would write by hand (e.g. a channel wall y = H: point y exactly H, n = (0, -1, 0)).
// tol = kCollapseTolerance x the diagonal of the mesh's bounding box (collapse_tolerance).

#include <optional>
#include <span>

#include "core/types.hpp"
#include "mesh/mesh.hpp"
#include "particles/boundary.hpp"

namespace frazil::coupling {

inline constexpr Real kCollapseTolerance = 1e-9;  // of the mesh's bounding-box diagonal
inline constexpr Real kAxisSnap = 1e-12;          // |n - e_axis| below which n = e_axis
inline constexpr Real kFlatZoneAngle = 1e-3;      // rad, as fluid::flat_patch

Real collapse_tolerance(const mesh::Mesh& mesh);
// n itself, or +-e_x, +-e_y, +-e_z exactly if |n - e| <= kAxisSnap.
Vec3 snap_to_axis(const Vec3& n);

// The planes (point, normal; the other fields default) or nullopt when they may not replace
// the faces.
std::optional<particles::Plane> patch_as_plane(const mesh::Mesh& mesh, const mesh::Patch& patch,
                                               Real tol);
std::optional<particles::Plane> zone_as_plane(const mesh::Mesh& mesh, std::span<const Index> faces,
                                              const Vec3& particles_side, Real tol);

}  // namespace frazil::coupling
