#pragma once
// Boundaries seen by the particles (method.md §3.4, §3.7; architecture.md "Mesh"):
// planes (walls, ideal or sieve filter, outlets) as a fast special case, and an interface
// for general boundary faces that the coupling implements from the mesh patches and the
// filter face zone (closest point on each face).
//
// A plane is {point, unit normal pointing into the particles' side, interaction}. The gap
// of particle i is D = (x_i - x_w).n - r_i. Interactions (case-file values):
//   block   wall or ideal filter: non-overlap constraint;
//   escape  outlet: a particle whose centre crosses the plane leaves and is counted;
//   stick   a particle that touches it is captured (frozen, a fixed obstacle);
//   sieve   filter that blocks particles of diameter >= cut_diameter, lets smaller ones pass.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "particles/particle_store.hpp"

namespace frazil::particles {

enum class PlaneInteraction { block, escape, stick, sieve };
PlaneInteraction plane_interaction_from_name(std::string_view name);  // InputError if unknown
std::string_view plane_interaction_name(PlaneInteraction interaction);

struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitY();  // unit, into the domain side
  PlaneInteraction interaction = PlaneInteraction::block;
  Real cut_diameter = 0;  // sieve only, m
  std::string name;
};

// Signed distance of x to the plane along its normal (> 0 on the particles' side).
inline Real plane_distance(const Plane& p, const Vec3& x) {
  return (x - p.point).dot(p.normal);
}
// True if a particle of diameter d interacts with the plane as an obstacle.
inline bool plane_blocks(const Plane& p, Real diameter) {
  return p.interaction == PlaneInteraction::block || p.interaction == PlaneInteraction::stick ||
         (p.interaction == PlaneInteraction::sieve && diameter >= p.cut_diameter);
}

// One particle-boundary candidate: `plane` is an index in the plane list, or `face` a
// boundary-face id from BoundaryFaces (exactly one is set, the other is kInvalidIndex).
struct BoundaryContact {
  Index particle = kInvalidIndex;
  Index plane = kInvalidIndex;
  Index face = kInvalidIndex;
  Vec3 normal = Vec3::Zero();  // unit, from the closest boundary point towards the centre
  Real gap = 0;                // D_c = distance - r, m
  PlaneInteraction interaction = PlaneInteraction::block;
};

// General boundary faces (implemented by the coupling from mesh patches/face zones).
class BoundaryFaces {
 public:
  virtual ~BoundaryFaces() = default;
  // Appends every face within gap < delta of a particle that acts as an obstacle for it
  // (sieve rules applied by the implementation).
  virtual void find_contacts(std::span<const Vec3> x, std::span<const Real> radius, Real delta,
                             std::vector<BoundaryContact>& out) const = 0;
  // Marks escaped every free particle that has left through an escape face; returns how
  // many. Faces without escape leave this default.
  virtual Index mark_escaped(std::span<const Vec3> /*x*/, std::span<const Real> /*radius*/,
                             std::span<ParticleState> /*state*/) const {
    return 0;
  }
};

}  // namespace frazil::particles
