#pragma once
// The deposit on a filter face zone of any 2D or 3D mesh (references.md §10, §13; the paper's
// channel deposit, deposit_monitor.hpp, is the case of a flat zone across a channel).
//
// The zone reaches the particles as collapsed planes and/or mesh faces (ZoneContacts: plane
// indices of the particle system, and mesh face ids that contacts name in their `face`). The
// deposit is the set of particles connected to those through active contacts (force > 0):
// breadth-first search over the contact-force network, seeded by the particles touching the
// zone, as analyse_deposit does. Each zone face f has its own upstream normal n_f (unit, towards
// the particles' side, so a curved or folded screen is measured face by face) and its upstream
// and downstream cells: the sides are the two components of the cell graph without the zone's
// faces (mesh/zone_sides.hpp), the upstream one holding the point `upstream`; on a face whose
// two cells stay connected around the zone (a zone that does not span the passage), or if
// `upstream` lies outside the mesh, the side is that of `upstream` relative to the face's plane.
//
// Reported (units SI; per unit depth in 2D where a 2D particle stands for a cylinder of depth
// 4r/3, particle_measure.hpp):
//   captured             particles in the deposit
//   captured_mass        sum (1 - eps_p) rho_ice V_p, V_p = particle_measure(r, dim): the ball
//                        volume in 3D, the disk area pi r^2 in 2D (= (4/3 pi r^3) * 3/(4r), kg/m)
//   face_thickness[f]    max over the deposit particles assigned to f of (x_p - x_f).n_f + r_p,
//                        and 0 without any (never negative); a particle is assigned to the zone
//                        face nearest to it (zone_face_locator.hpp: the face it projects on)
//   thickness_max/mean   max / area-weighted mean of face_thickness over all zone faces
//   covered_fraction     area share of the zone faces with face_thickness > 0
//   solid_fraction       volume-weighted mean alpha of the cells holding deposit particle
//                        centres (each cell once; analyse_deposit's mean_alpha)
//   fuel_fraction        1 - solid_fraction (1 - eps_p): the fuel between and inside the
//                        particles; eps_p is the deposit's porosity (the common value when all
//                        deposit particles share it, else their volume-weighted mean)
//   pressure_difference  sum_f A_f (p_up(f) - p_down(f)) / sum_f A_f over the cell pressures on
//                        either side of each face [Pa]. This is the difference of the two cells'
//                        own values, which includes the fluid's drop over half a cell on each
//                        side; FluidSolver::pressure_drop_across_zone is another quantity, the
//                        jump the model puts on the faces (0 for an ideal filter).
//   zone_force           force of the zone on the deposit along the normals, sum over the
//                        contacts with the zone of lambda_c (e_c . n_f) [N; N/m in 2D, each
//                        contact scaled by 3/(4 r)], n_f of the contact's face (the particle's
//                        assigned face for a contact with a plane)
//   radius bins          counts of the deposit particles per radius bin: [e_k, e_k+1), the last
//                        bin closed; by default n_radius_bins equal bins from the smallest to
//                        the largest deposit radius of each measure (no bins for an empty
//                        deposit, one bin [r, r] when all radii are equal); with fixed edges,
//                        radii outside [e_0, e_n] are not counted; radius_bin_mass: the ice
//                        mass of each bin, as captured_mass counts it

#include <span>
#include <unordered_map>
#include <vector>

#include "core/types.hpp"
#include "coupling/particle_id_map.hpp"
#include "coupling/zone_face_locator.hpp"
#include "mesh/mesh.hpp"
#include "particles/contact/contact_forces.hpp"
#include "particles/particle_store.hpp"

namespace frazil::coupling {

// What the zone became for the particles: plane indices and mesh face ids.
struct ZoneContacts {
  std::vector<Index> planes;
  std::vector<Index> faces;
};

struct ZoneDepositParams {
  Real ice_density = 917;  // rho_ice of the particles' solid, kg/m^3, > 0
  // Fixed radius bin edges (m, strictly increasing, at least 2) for a size distribution that
  // compares from one time to the next; empty: n_radius_bins bins fitted to each deposit.
  std::vector<Real> radius_bin_edges;
  Index n_radius_bins = 10;  // >= 1
};

struct ZoneDepositStats {
  Index captured = 0;
  Real captured_mass = 0;
  Real thickness_mean = 0, thickness_max = 0;
  Real covered_fraction = 0;
  std::vector<Real> face_thickness;  // per zone face, in zone.faces order
  Real solid_fraction = 0;
  Real fuel_fraction = 1;
  Real pressure_difference = 0;
  Real zone_force = 0;
  std::vector<char> in_deposit;  // per store index
  std::vector<Real> radius_bin_edges;
  std::vector<Index> radius_bin_counts;
  std::vector<Real> radius_bin_mass;  // kg (kg/m in 2D), per bin
};

class ZoneDeposit {
 public:
  // zone: internal faces of `mesh`; contacts.faces must be faces of the zone; upstream: a point
  // on the particles' side. Throws InputError on an empty zone, a face that is not internal or
  // not in the zone, or invalid params. The mesh must outlive the object.
  ZoneDeposit(const mesh::Mesh& mesh, const mesh::FaceZone& zone, ZoneContacts contacts,
              const Vec3& upstream, ZoneDepositParams params = {});

  // ids: the id <-> position map in step with `store`; host: cell of each particle (store
  // order, kInvalidIndex if none); alpha and pressure: per cell. dt is unused by the quantities
  // above (kept for drag-based quantities over the step).
  ZoneDepositStats measure(const particles::ParticleStore& store, const ParticleIdMap& ids,
                           const particles::contact::ContactForceNetwork& net,
                           std::span<const Index> host, std::span<const Real> alpha,
                           std::span<const Real> pressure, Real dt) const;

  std::span<const Index> faces() const { return faces_; }
  // Per zone face: unit normal towards the particles' side, and the cells on either side.
  std::span<const Vec3> upstream_normals() const { return normal_up_; }
  std::span<const Index> upstream_cells() const { return cell_up_; }
  std::span<const Index> downstream_cells() const { return cell_down_; }

 private:
  bool touches_zone(const particles::contact::ContactForceNetwork& net, Index c) const;
  void bin_radii(std::span<const Real> radius, std::span<const Real> mass,
                 ZoneDepositStats& s) const;

  const mesh::Mesh* mesh_;
  std::vector<Index> faces_;
  ZoneContacts contacts_;
  ZoneDepositParams params_;
  std::vector<Vec3> normal_up_;
  std::vector<Index> cell_up_, cell_down_;
  std::unordered_map<Index, Index> slot_of_face_;
  Real zone_area_ = 0;
  ZoneFaceLocator locator_;
};

}  // namespace frazil::coupling
