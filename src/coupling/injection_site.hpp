#pragma once
// Where an injector puts its particles: positions uniformly distributed by area over a named
// boundary patch, moved inside the domain along the face's inward normal.
//
// sample(r, depth): a face chosen by area (3D: a triangle of the faces' fans about their mean
// points, by area), a point uniform on it (2D: on the segment; 3D: in the triangle by the
// square-root rule, Turk, "Generating random points in triangles", Graphics Gems I, 1990), then
// moved along that face's inward unit normal by r + U(0, depth). A point closer than r to the
// patch's rim (2D: the end points of the patch, the points used by one of its faces; 3D: its
// boundary edges, those used by one of its faces) is refused, so a particle starts clear of the
// walls the patch meets; the caller counts it as a failed attempt.
//
// Axis-aligned slab: a straight 2D patch (fluid::patch_segment) or a 3D rectangle
// (fluid::disk_or_rectangle) whose normal and sides lie along coordinate axes is sampled as a
// box instead: first the coordinate along the normal axis, x0 +- (r + U(0, depth)), then each
// cross coordinate U(lo + r, hi - r) in increasing axis order (lo, hi the patch's extent). The
// box holds exactly the positions the general rule accepts, and the channel's inlet at x = 0
// gives the positions of the original slab injector bit for bit (the same draws, the same
// arithmetic).
//
// near_patch(x, d): whether x lies within d of the patch's faces, for pruning the overlap test
// of a new particle to the existing particles that can touch it; a bounding box is tried first.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "coupling/random.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {
class FluidSolver;
}

namespace frazil::coupling {

class InjectionSite {
 public:
  // InputError naming the patch if the mesh has none of that name or it has no faces.
  InjectionSite(const mesh::Mesh& mesh, std::string_view patch);

  const std::string& patch() const { return patch_; }
  int dim() const { return dim_; }
  Real area() const { return area_; }  // m^2 (2D: m)
  // True when sampled as an axis-aligned slab (above).
  bool is_axis_aligned_slab() const { return slab_.has_value(); }
  // The smallest width of the slab across the patch (m); +inf for a general patch.
  Real slab_width() const;

  // A position for a particle of radius r, or nullopt if the point falls within r of the rim.
  std::optional<Vec3> sample(Real radius, Real depth, Random& rng) const;

  // Volume flux into the domain through the patch: -flow_rate(patch) (m^3/s; m^2/s per unit
  // depth in 2D).
  Real inflow(const fluid::FluidSolver& fluid) const;

  // Distance from x to the nearest point of the patch's faces (m).
  Real distance_to_patch(const Vec3& x) const;
  // distance_to_patch(x) < d, with a bounding-box test first.
  bool near_patch(const Vec3& x, Real d) const;

 private:
  // A segment (2D) or fan triangle (3D) of a face, with that face's inward unit normal.
  struct Piece {
    Vec3 a, b, c;  // c unused in 2D
    Vec3 inward;
  };
  struct Slab {
    int normal_axis = 0;
    Real sign = 1;  // +1: the domain lies on the side of increasing coordinate
    Real x0 = 0;    // the patch's coordinate along the normal axis
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // its extent along the cross axes
  };
  void build_pieces(const mesh::Mesh& mesh, Index start, Index size);
  void build_rim(const mesh::Mesh& mesh, Index start, Index size);
  void detect_slab(const mesh::Mesh& mesh);
  Real distance_to_rim(const Vec3& x) const;

  std::string patch_;
  int dim_ = 0;
  Real area_ = 0;
  std::vector<Piece> pieces_;
  std::vector<Real> cumulative_;  // cumulative piece areas, cumulative_.back() = area_
  std::vector<Vec3> rim_points_;  // 2D
  std::vector<std::pair<Vec3, Vec3>> rim_edges_;  // 3D
  Vec3 box_lo_ = Vec3::Zero(), box_hi_ = Vec3::Zero();
  std::optional<Slab> slab_;
};

}  // namespace frazil::coupling
