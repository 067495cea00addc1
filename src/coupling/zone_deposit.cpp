#include "coupling/zone_deposit.hpp"

#include <algorithm>
#include <deque>
#include <string>

#include "core/error.hpp"
#include "coupling/particle_measure.hpp"
#include "mesh/point_locator.hpp"
#include "mesh/zone_sides.hpp"

namespace frazil::coupling {

namespace {

void validate(const ZoneDepositParams& p) {
  if (!(p.ice_density > 0)) {
    throw InputError("zone deposit: ice_density = " + std::to_string(p.ice_density) +
                     " is outside (0, inf) kg/m^3");
  }
  if (p.radius_bin_edges.empty()) {
    if (p.n_radius_bins < 1) {
      throw InputError("zone deposit: n_radius_bins = " + std::to_string(p.n_radius_bins) +
                       " is outside [1, inf)");
    }
    return;
  }
  if (p.radius_bin_edges.size() < 2) {
    throw InputError("zone deposit: radius_bin_edges needs at least 2 edges");
  }
  for (std::size_t k = 1; k < p.radius_bin_edges.size(); ++k) {
    if (!(p.radius_bin_edges[k] > p.radius_bin_edges[k - 1])) {
      throw InputError("zone deposit: radius_bin_edges must increase strictly (edge " +
                       std::to_string(k) + " = " + std::to_string(p.radius_bin_edges[k]) +
                       " <= " + std::to_string(p.radius_bin_edges[k - 1]) + ")");
    }
  }
}

// The zone's faces, checked to be internal faces of the mesh before anything reads their geometry.
const std::vector<Index>& internal_faces(const mesh::Mesh& mesh, const mesh::FaceZone& zone) {
  for (const Index f : zone.faces) {
    if (f < 0 || f >= mesh.n_internal_faces()) {
      throw InputError("zone deposit: face " + std::to_string(f) + " of zone '" + zone.name +
                       "' is not an internal face (0 <= f < " +
                       std::to_string(mesh.n_internal_faces()) + ")");
    }
  }
  return zone.faces;
}

}  // namespace

ZoneDeposit::ZoneDeposit(const mesh::Mesh& mesh, const mesh::FaceZone& zone, ZoneContacts contacts,
                         const Vec3& upstream, ZoneDepositParams params)
    : mesh_(&mesh),
      faces_(internal_faces(mesh, zone)),
      contacts_(std::move(contacts)),
      params_(std::move(params)),
      locator_(mesh, faces_) {
  validate(params_);
  const std::vector<Index> side = mesh::zone_sides(mesh, faces_);
  const Index up = mesh::PointLocator(mesh).locate(upstream);  // kInvalidIndex: outside
  const Index n = static_cast<Index>(faces_.size());
  normal_up_.resize(faces_.size());
  cell_up_.resize(faces_.size());
  cell_down_.resize(faces_.size());
  for (Index k = 0; k < n; ++k) {
    const Index f = faces_[k];
    if (!slot_of_face_.emplace(f, k).second) {
      throw InputError("zone deposit: face " + std::to_string(f) + " of zone '" + zone.name +
                       "' is listed twice");
    }
    const Index o = mesh.owner(f), nb = mesh.neighbour(f);
    const Vec3 s_hat = mesh.face_area_vector(f) / mesh.face_area(f);  // owner -> neighbour
    bool owner_upstream;
    if (up != kInvalidIndex && side[o] != side[nb] && (side[o] == side[up] || side[nb] == side[up]))
      owner_upstream = side[o] == side[up];
    else
      owner_upstream = (upstream - mesh.face_centroid(f)).dot(s_hat) < 0;
    normal_up_[k] = owner_upstream ? Vec3(-s_hat) : s_hat;
    cell_up_[k] = owner_upstream ? o : nb;
    cell_down_[k] = owner_upstream ? nb : o;
    zone_area_ += mesh.face_area(f);
  }
  for (const Index f : contacts_.faces) {
    if (!slot_of_face_.contains(f)) {
      throw InputError("zone deposit: particle face " + std::to_string(f) +
                       " is not a face of zone '" + zone.name + "'");
    }
  }
}

bool ZoneDeposit::touches_zone(const particles::contact::ContactForceNetwork& net, Index c) const {
  if (net.id_j[c] != kInvalidIndex) return false;
  const Index plane = net.plane[c], face = net.face[c];
  if (plane != kInvalidIndex)
    return std::find(contacts_.planes.begin(), contacts_.planes.end(), plane) !=
           contacts_.planes.end();
  return face != kInvalidIndex && slot_of_face_.contains(face);
}

ZoneDepositStats ZoneDeposit::measure(const particles::ParticleStore& store,
                                      const ParticleIdMap& ids,
                                      const particles::contact::ContactForceNetwork& net,
                                      std::span<const Index> host, std::span<const Real> alpha,
                                      std::span<const Real> pressure,
                                      [[maybe_unused]] Real dt) const {
  ZoneDepositStats s;
  const mesh::Mesh& mesh = *mesh_;
  const Index n = store.size();
  const int dim = mesh.dim();
  const auto rad = store.radius();
  const auto x = store.position();
  const auto eps = store.porosity();
  FRAZIL_ASSERT(std::ssize(host) == n);
  FRAZIL_ASSERT(std::ssize(alpha) == mesh.n_cells() && std::ssize(pressure) == mesh.n_cells());

  // Deposit: breadth-first search over the active particle-particle contacts from the particles
  // touching the zone.
  std::vector<std::vector<Index>> adj(static_cast<std::size_t>(n));
  std::deque<Index> queue;
  s.in_deposit.assign(static_cast<std::size_t>(n), 0);
  for (Index c = 0; c < net.size(); ++c) {
    if (!(net.force[c] > 0)) continue;
    const Index a = ids.position(net.id_i[c]);
    if (a == kInvalidIndex) continue;
    if (net.id_j[c] != kInvalidIndex) {
      const Index b = ids.position(net.id_j[c]);
      if (b == kInvalidIndex) continue;
      adj[a].push_back(b);
      adj[b].push_back(a);
    } else if (touches_zone(net, c) && !s.in_deposit[a]) {
      s.in_deposit[a] = 1;
      queue.push_back(a);
    }
  }
  while (!queue.empty()) {
    const Index a = queue.front();
    queue.pop_front();
    for (const Index b : adj[a])
      if (!s.in_deposit[b]) {
        s.in_deposit[b] = 1;
        queue.push_back(b);
      }
  }

  // Thickness per zone face, mass, solid fraction and porosity of the deposit.
  std::vector<Index> slot_of(static_cast<std::size_t>(n), kInvalidIndex);
  s.face_thickness.assign(faces_.size(), 0);
  std::vector<char> cell_seen(static_cast<std::size_t>(mesh.n_cells()), 0);
  std::vector<Real> deposit_radius, deposit_mass;
  Real vol = 0, alpha_vol = 0, eps_vol = 0, measure_sum = 0;
  bool common_eps = true;
  Real eps_first = 0;
  for (Index p = 0; p < n; ++p) {
    if (!s.in_deposit[p]) continue;
    if (s.captured == 0) eps_first = eps[p];
    common_eps = common_eps && eps[p] == eps_first;
    ++s.captured;
    deposit_radius.push_back(rad[p]);
    const Index k = locator_.nearest(x[p]);
    slot_of[p] = k;
    const Vec3 d = x[p] - mesh.face_centroid(faces_[k]);
    s.face_thickness[k] = std::max(s.face_thickness[k], d.dot(normal_up_[k]) + rad[p]);
    const Real v_p = particle_measure(rad[p], dim);
    deposit_mass.push_back((1 - eps[p]) * params_.ice_density * v_p);
    s.captured_mass += deposit_mass.back();
    eps_vol += eps[p] * v_p;
    measure_sum += v_p;
    const Index h = host[p];
    if (h != kInvalidIndex && !cell_seen[h]) {
      cell_seen[h] = 1;
      vol += mesh.cell_volume(h);
      alpha_vol += alpha[h] * mesh.cell_volume(h);
    }
  }
  s.solid_fraction = vol > 0 ? alpha_vol / vol : 0;
  const Real eps_p = s.captured == 0 ? 0 : common_eps ? eps_first : eps_vol / measure_sum;
  s.fuel_fraction = 1 - s.solid_fraction * (1 - eps_p);

  Real covered_area = 0, thickness_area = 0;
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const Real area = mesh.face_area(faces_[k]);
    s.thickness_max = std::max(s.thickness_max, s.face_thickness[k]);
    thickness_area += s.face_thickness[k] * area;
    if (s.face_thickness[k] > 0) covered_area += area;
  }
  s.thickness_mean = thickness_area / zone_area_;
  s.covered_fraction = covered_area / zone_area_;

  // Force of the zone on the deposit, in the order of the network (as analyse_deposit).
  for (Index c = 0; c < net.size(); ++c) {
    if (!(net.force[c] > 0) || !touches_zone(net, c)) continue;
    const Index a = ids.position(net.id_i[c]);
    if (a == kInvalidIndex) continue;
    const Index k = net.plane[c] != kInvalidIndex ? slot_of[a] : slot_of_face_.at(net.face[c]);
    s.zone_force += net.force[c] * net.normal[c].dot(normal_up_[k]) * depth_factor(rad[a], dim);
  }

  Real dp_area = 0;
  for (std::size_t k = 0; k < faces_.size(); ++k)
    dp_area += (pressure[cell_up_[k]] - pressure[cell_down_[k]]) * mesh.face_area(faces_[k]);
  s.pressure_difference = dp_area / zone_area_;

  bin_radii(deposit_radius, deposit_mass, s);
  return s;
}

void ZoneDeposit::bin_radii(std::span<const Real> radius, std::span<const Real> mass,
                            ZoneDepositStats& s) const {
  if (!params_.radius_bin_edges.empty()) {
    s.radius_bin_edges = params_.radius_bin_edges;
  } else if (!radius.empty()) {
    const auto [lo, hi] = std::minmax_element(radius.begin(), radius.end());
    const Index nb = *lo == *hi ? 1 : params_.n_radius_bins;
    s.radius_bin_edges.resize(static_cast<std::size_t>(nb) + 1);
    for (Index k = 0; k < nb; ++k) s.radius_bin_edges[k] = *lo + (*hi - *lo) * k / nb;
    s.radius_bin_edges.back() = *hi;  // exactly the largest radius: it falls in the last bin
  }
  const auto& e = s.radius_bin_edges;
  if (e.size() < 2) return;
  s.radius_bin_counts.assign(e.size() - 1, 0);
  s.radius_bin_mass.assign(e.size() - 1, 0.0);
  for (std::size_t p = 0; p < radius.size(); ++p) {
    const Index bin = size_class(e, radius[p]);
    if (bin < 0) continue;
    ++s.radius_bin_counts[static_cast<std::size_t>(bin)];
    s.radius_bin_mass[static_cast<std::size_t>(bin)] += mass[p];
  }
}

}  // namespace frazil::coupling
