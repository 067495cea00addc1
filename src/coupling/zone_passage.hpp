#pragma once
// The particles that cross a face zone: the ice a by-pass valve lets through, or what passes a
// sieve. A particle crosses when the segment from its position before a step to its position
// after it meets one of the zone's faces (a segment in 2D, the triangle fan of a polygon in 3D);
// the direction is the zone's upstream-to-downstream side at that face. Particles injected or
// escaped during the step have one end only and are not counted. A particle moves a fraction
// of a cell per step (the particle sub-steps keep it so, method.md §4.8), so crossing a face
// and coming back within one step is not seen.
//
// Mass: the ice of the particle, (1 - eps_p) rho_ice times its measure (disk area in 2D: per
// unit depth, as coupling/zone_deposit.hpp counts the deposit).
//
// Size classes: with radius edges e_0 < ... < e_n, the crossings downstream are also counted per
// class [e_k, e_k+1) (the last closed; particle_measure.hpp, size_class), with their mass; radii
// outside [e_0, e_n] are in no class.

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"
#include "particles/particle_store.hpp"

namespace frazil::coupling {

struct ZonePassageTotals {
  std::int64_t passed = 0;    // crossings from upstream to downstream since the start
  std::int64_t returned = 0;  // crossings back upstream
  Real passed_mass = 0;       // ice mass of the crossings downstream [kg; kg/m in 2D]
  Real returned_mass = 0;     // ... and back upstream
  std::vector<std::int64_t> passed_by_class;  // per size class (empty without classes)
  std::vector<Real> passed_mass_by_class;
};

class ZonePassage {
 public:
  // faces: the zone's internal faces; upstream_sign[k]: +1 where the owner of faces[k] is
  // upstream, -1 where its neighbour is (fluid/zone_upstream_side.hpp); class_edges: the size
  // classes' radius edges (m, strictly increasing, none or at least 2). InputError otherwise.
  ZonePassage(const mesh::Mesh& mesh, std::vector<Index> faces, std::vector<int> upstream_sign,
              Real ice_density, std::vector<Real> class_edges = {});

  // Before a step: where each particle is.
  void remember(const particles::ParticleStore& store);
  // After it: counts the particles whose move crossed the zone.
  void count(const particles::ParticleStore& store);

  const ZonePassageTotals& totals() const { return totals_; }
  const std::vector<Real>& class_edges() const { return edges_; }
  // InputError if the totals do not have one value per size class.
  void restore(const ZonePassageTotals& totals);

 private:
  // +1 / -1 when a -> b crosses face k downstream / upstream, 0 when it misses it.
  int crossing(std::size_t k, const Vec3& a, const Vec3& b) const;

  const mesh::Mesh* mesh_;
  std::vector<Index> faces_;
  std::vector<Vec3> downstream_;  // unit normal per face, pointing downstream
  Vec3 lo_, hi_;                  // box of the zone's points
  Real ice_density_;
  std::vector<Real> edges_;
  std::unordered_map<Index, Vec3> before_;
  ZonePassageTotals totals_;
};

}  // namespace frazil::coupling
