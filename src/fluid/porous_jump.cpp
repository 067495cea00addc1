#include "fluid/porous_jump.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "core/error.hpp"

namespace frazil::fluid {

namespace {

bool finite_positive(Real v) {
  return std::isfinite(v) && v > 0.0;
}

// Union-find with path halving.
Index find_root(std::vector<Index>& parent, Index c) {
  while (parent[c] != c) {
    parent[c] = parent[parent[c]];
    c = parent[c];
  }
  return c;
}

}  // namespace

void validate(const PorousJumpParams& p, const char* prefix) {
  const std::string pre(prefix);
  if (!finite_positive(p.permeability)) {
    throw InputError(pre + "permeability = " + std::to_string(p.permeability) +
                     " is outside (0, inf) m^2");
  }
  if (!finite_positive(p.thickness)) {
    throw InputError(pre + "thickness = " + std::to_string(p.thickness) + " is outside (0, inf) m");
  }
  if (!std::isfinite(p.inertial_resistance) || p.inertial_resistance < 0.0) {
    throw InputError(pre + "inertial_resistance = " + std::to_string(p.inertial_resistance) +
                     " is outside [0, inf) 1/m");
  }
  if (!std::isfinite(p.preload) || p.preload < 0.0) {
    throw InputError(pre + "preload = " + std::to_string(p.preload) + " is outside [0, inf) Pa");
  }
  if (p.preload > 0.0 && !finite_positive(p.preload_speed)) {
    throw InputError(pre + "preload_speed = " + std::to_string(p.preload_speed) +
                     " is outside (0, inf) m/s (needed with a preload)");
  }
}

PorousJump::PorousJump(const mesh::Mesh& mesh, std::span<const Index> faces,
                       const PorousJumpParams& params, Real viscosity, Real density)
    : PorousJump(mesh, {PorousJumpZone{"", {faces.begin(), faces.end()}, params}}, viscosity,
                 density) {}

PorousJump::PorousJump(const mesh::Mesh& mesh, std::vector<PorousJumpZone> zones, Real viscosity,
                       Real density)
    : mesh_(&mesh), viscosity_(viscosity), density_(density) {
  if (zones.empty()) throw InputError("porous jump: no zone");
  const Index ni = mesh.n_internal_faces();
  const Index nc = mesh.n_cells();
  std::vector<Index> in_zone(static_cast<std::size_t>(ni), kInvalidIndex);
  zone_begin_.push_back(0);
  for (std::size_t z = 0; z < zones.size(); ++z) {
    names_.push_back(zones[z].name);
    params_.push_back(zones[z].params);
    const std::string pre = zones[z].name.empty() ? "porous_jump." : "zone." + zones[z].name + ".";
    validate(params_.back(), pre.c_str());
    if (zones[z].faces.empty()) throw InputError(label(z) + ": no faces (the zone is empty)");
    for (const Index f : zones[z].faces) {
      if (f < 0 || f >= ni) {
        throw InputError(label(z) + ": face " + std::to_string(f) +
                         " is not an internal face (0 <= f < " + std::to_string(ni) + ")");
      }
      if (in_zone[f] == static_cast<Index>(z)) {
        throw InputError(label(z) + ": face " + std::to_string(f) + " is listed twice");
      }
      if (in_zone[f] != kInvalidIndex) {
        throw InputError(label(z) + ": face " + std::to_string(f) + " is also in " +
                         label(static_cast<std::size_t>(in_zone[f])) +
                         " (zones must not share faces)");
      }
      in_zone[f] = static_cast<Index>(z);
      faces_.push_back(f);
      zone_of_.push_back(static_cast<Index>(z));
    }
    zone_begin_.push_back(static_cast<Index>(faces_.size()));
  }
  // Sides: connected components of the cell graph without the faces of every zone.
  std::vector<Index> parent(static_cast<std::size_t>(nc));
  std::iota(parent.begin(), parent.end(), Index{0});
  for (Index f = 0; f < ni; ++f) {
    if (in_zone[f] != kInvalidIndex) continue;
    const Index a = find_root(parent, mesh.owner(f)), b = find_root(parent, mesh.neighbour(f));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  side_.resize(static_cast<std::size_t>(nc));
  for (Index c = 0; c < nc; ++c) side_[c] = find_root(parent, c);
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const Index f = faces_[k];
    if (side_[mesh.owner(f)] == side_[mesh.neighbour(f)]) {
      const bool several = names_.size() > 1;
      throw InputError(label(static_cast<std::size_t>(zone_of_[k])) +
                       ": the zone does not separate the domain (cells " +
                       std::to_string(mesh.owner(f)) + " and " + std::to_string(mesh.neighbour(f)) +
                       " of zone face " + std::to_string(f) + " are connected around it" +
                       (several ? " by a path that crosses no porous jump zone" : "") +
                       "); the medium must span the flow passage");
    }
  }
}

std::string PorousJump::label(std::size_t zone) const {
  return names_[zone].empty() ? std::string("porous jump zone")
                              : "porous jump zone '" + names_[zone] + "'";
}

std::optional<std::size_t> PorousJump::find_zone(std::string_view name) const {
  for (std::size_t z = 0; z < names_.size(); ++z) {
    if (names_[z] == name) return z;
  }
  return std::nullopt;
}

std::vector<PorousJumpZone> PorousJump::zones() const {
  std::vector<PorousJumpZone> out;
  for (std::size_t z = 0; z < names_.size(); ++z) {
    out.push_back({names_[z],
                   {faces_.begin() + zone_begin_[z], faces_.begin() + zone_begin_[z + 1]},
                   params_[z]});
  }
  return out;
}

void PorousJump::set_params(std::size_t zone, const PorousJumpParams& params) {
  const std::string pre = names_[zone].empty() ? "porous_jump." : "zone." + names_[zone] + ".";
  validate(params, pre.c_str());
  params_[zone] = params;
}

Real PorousJump::resistance(std::size_t zone, Real u_n) const {
  const PorousJumpParams& p = params_[zone];
  const Real t = p.thickness;
  return viscosity_ * t / p.permeability +
         0.5 * p.inertial_resistance * density_ * t * std::abs(u_n);
}

Real PorousJump::inertial_factor(std::size_t zone) const {
  const PorousJumpParams& p = params_[zone];
  return 0.5 * p.inertial_resistance * density_ * p.thickness;
}

Real PorousJump::preload_jump(std::size_t zone, Real u_n) const {
  const PorousJumpParams& p = params_[zone];
  if (p.preload == 0.0) return 0.0;
  return p.preload * u_n / std::hypot(u_n, p.preload_speed);
}

Real PorousJump::preload_slope(std::size_t zone, Real u_n) const {
  const PorousJumpParams& p = params_[zone];
  if (p.preload == 0.0) return 0.0;
  const Real h = std::hypot(u_n, p.preload_speed);
  return p.preload * p.preload_speed * p.preload_speed / (h * h * h);
}

Real PorousJump::linearise(std::size_t zone, Real u0, Real& c0) const {
  const Real b = inertial_factor(zone);
  // R_t = dJ/du = mu t/K + 2 b |u0| + the preload's slope; c0 = J(u0) - R_t u0, which is
  // -b |u0| u0 without a preload.
  const Real rt = resistance(zone, u0) + b * std::abs(u0) + preload_slope(zone, u0);
  c0 = params_[zone].preload == 0.0 ? -b * std::abs(u0) * u0 : jump(zone, u0) - rt * u0;
  return rt;
}

void PorousJump::jumps(std::span<const Real> flux, std::vector<Real>& out) const {
  out.resize(faces_.size());
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const Index f = faces_[k];
    out[k] =
        jump(static_cast<std::size_t>(zone_of_[k]), flux[f] / (density_ * mesh_->face_area(f)));
  }
}

void PorousJump::linearised_jumps(std::span<const Real> flux0, std::span<const Real> flux,
                                  std::vector<Real>& out) const {
  out.resize(faces_.size());
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const Index f = faces_[k];
    const auto z = static_cast<std::size_t>(zone_of_[k]);
    const Real ra = density_ * mesh_->face_area(f);
    const Real u0 = flux0[f] / ra, u = flux[f] / ra;
    Real c0 = 0.0;
    const Real rt = linearise(z, u0, c0);
    out[k] = jump(z, u0) + rt * (u - u0);
  }
}

void PorousJump::apply_to_prediction(const FvGeometry& g, std::span<const Real> flux,
                                     FaceFluxPrediction& pred) const {
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const Index f = faces_[k];
    const auto z = static_cast<std::size_t>(zone_of_[k]);
    const Real area = mesh_->face_area(f);
    const Real u0 = flux[f] / (density_ * area);  // previous iterate
    // Newton: J(u) ~ J(u0) + R_t (u - u0) = c0 + R_t u (linearise).
    Real c0 = 0.0;
    const Real rt = linearise(z, u0, c0);
    const Real dc = pred.d_face[f] * g.coeff[f];
    // Without a preload c0 = -b |u0| u0, written out as before the preload existed (its bits).
    const Real b = inertial_factor(z);
    const Real explicit_part =
        params_[z].preload == 0.0 ? density_ * dc * b * std::abs(u0) * u0 : -density_ * dc * c0;
    pred.flux[f] = (pred.flux[f] + explicit_part) / (1.0 + dc * rt / area);
    const Real a = pred.p_coeff[f];
    pred.p_coeff[f] = a / (1.0 + a * rt / (density_ * area));
  }
}

void PorousJump::bind_gradient(const LeastSquaresGradient& op) {
  const mesh::Mesh& m = *mesh_;
  const Index ni = m.n_internal_faces();
  const auto offset = op.stencil_offset();
  const auto source = op.stencil_source();
  // Zone faces of each cell (slots), for a local search of the faces between two cells.
  std::vector<std::vector<Index>> cell_slots(static_cast<std::size_t>(m.n_cells()));
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    cell_slots[m.owner(faces_[k])].push_back(static_cast<Index>(k));
    cell_slots[m.neighbour(faces_[k])].push_back(static_cast<Index>(k));
  }
  auto pair_matches = [&](Index slot, Index a, Index b) {
    const Index so = side_[m.owner(faces_[slot])], sn = side_[m.neighbour(faces_[slot])];
    return (so == a && sn == b) || (so == b && sn == a);
  };
  op_ = &op;
  crossings_.clear();
  slot_.clear();
  weight_.clear();
  std::vector<Index> cand;
  const auto alternate = op.alternate_offset();
  auto bind_entries = [&](Index c, Index begin, Index end, bool alt) {
    const Index sc = side_[c];
    for (Index k = begin; k < end; ++k) {
      const Index s = source[k];
      const Index fb = s >= 0 ? kInvalidIndex : ni + (-s - 1);
      const Index ss = s >= 0 ? side_[s] : side_[m.owner(fb)];
      if (ss == sc) continue;
      const Vec3 xs = s >= 0 ? m.cell_centroid(s) : m.face_centroid(fb);
      // Candidates: zone faces of c and of its stencil cells between the two sides; all zone
      // faces between them if none.
      cand.clear();
      auto add = [&](Index slot) {
        if (pair_matches(slot, sc, ss)) cand.push_back(slot);
      };
      for (const Index slot : cell_slots[c]) add(slot);
      for (Index j = offset[c]; j < offset[c + 1]; ++j) {
        if (source[j] >= 0) {
          for (const Index slot : cell_slots[source[j]]) add(slot);
        }
      }
      if (cand.empty()) {
        for (Index slot = 0; slot < static_cast<Index>(faces_.size()); ++slot) add(slot);
      }
      if (cand.empty()) {
        throw InputError("porous jump zone: the pressure-gradient stencil of cell " +
                         std::to_string(c) +
                         " reaches a side of the zone that no zone face separates from its own "
                         "(zones too close together for the mesh)");
      }
      std::sort(cand.begin(), cand.end());
      cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
      if (names_.size() > 1) keep_nearest_zone(xs, cand);
      Crossing x{c, k, static_cast<Index>(slot_.size()), 0, alt};
      fit_jump_at(xs, cand, sc);
      x.end = static_cast<Index>(slot_.size());
      crossings_.push_back(x);
    }
  };
  for (Index c = 0; c + 1 < static_cast<Index>(offset.size()); ++c) {
    bind_entries(c, offset[c], offset[c + 1], false);
    bind_entries(c, alternate[c], alternate[c + 1], true);
  }
}

void PorousJump::keep_nearest_zone(const Vec3& xs, std::vector<Index>& cand) const {
  // J jumps where two zones meet (a filter next to a valve): the fit takes one zone's faces.
  Index nearest = cand.front();
  Real best = std::numeric_limits<Real>::max();
  for (const Index slot : cand) {
    const Real d = (mesh_->face_centroid(faces_[slot]) - xs).squaredNorm();
    if (d < best) {
      best = d;
      nearest = slot;
    }
  }
  const Index zone = zone_of_[nearest];
  std::erase_if(cand, [&](Index slot) { return zone_of_[slot] != zone; });
}

void PorousJump::fit_jump_at(const Vec3& xs, const std::vector<Index>& cand, Index side_c) {
  // J at the foot of x_s on the zone: weighted linear least squares of the candidates' jumps in
  // the tangent coordinates of the nearest zone face (exact for a linear J along a plane zone),
  // as weights on the slots; the nearest face's jump alone when the fit is degenerate.
  const mesh::Mesh& m = *mesh_;
  const int dim = m.dim();
  auto signed_slot = [&](Index slot, Real w) {
    const Real sign = side_[m.owner(faces_[slot])] == side_c ? 1.0 : -1.0;
    slot_.push_back(slot);
    weight_.push_back(sign * w);
  };
  Index nearest = cand.front();
  Real best = std::numeric_limits<Real>::max();
  for (const Index slot : cand) {
    const Real d = (m.face_centroid(faces_[slot]) - xs).squaredNorm();
    if (d < best) {
      best = d;
      nearest = slot;
    }
  }
  const int nu = dim;  // a, and dim - 1 tangent slopes
  if (static_cast<int>(cand.size()) < nu) {
    signed_slot(nearest, 1.0);
    return;
  }
  const Vec3 n = m.face_area_vector(faces_[nearest]).normalized();
  Vec3 e1 = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  e1 = (e1 - e1.dot(n) * n).normalized();
  if (dim == 2) e1 = Vec3(-n.y(), n.x(), 0.0);
  const Vec3 e2 = n.cross(e1);
  const Real h = std::sqrt(best) + 1e-300;
  const auto rows = static_cast<Eigen::Index>(cand.size());
  Eigen::MatrixXd a(rows, nu);
  std::vector<Real> sw(cand.size());
  for (Eigen::Index r = 0; r < rows; ++r) {
    const Vec3 t = m.face_centroid(faces_[cand[static_cast<std::size_t>(r)]]) - xs;
    sw[static_cast<std::size_t>(r)] = h / std::sqrt(t.squaredNorm() + 1e-300);
    a(r, 0) = sw[static_cast<std::size_t>(r)];
    a(r, 1) = sw[static_cast<std::size_t>(r)] * t.dot(e1) / h;
    if (dim == 3) a(r, 2) = sw[static_cast<std::size_t>(r)] * t.dot(e2) / h;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-8);
  if (qr.rank() < nu) {
    signed_slot(nearest, 1.0);
    return;
  }
  const Eigen::MatrixXd pinv = qr.solve(Eigen::MatrixXd::Identity(rows, rows));
  for (Eigen::Index r = 0; r < rows; ++r) {
    signed_slot(cand[static_cast<std::size_t>(r)], pinv(0, r) * sw[static_cast<std::size_t>(r)]);
  }
}

void PorousJump::add_to_gradient(std::span<const Real> jumps, std::span<Vec3> grad) const {
  // grad_c = sum_k coeff_k (phi_k - phi_c) with phi_k -> phi_k + sign J(x_k) (k across the zone).
  if (op_ == nullptr) return;  // no crossings before bind_gradient
  const std::span<const Real> theta = op_->entry_scale();
  const std::span<const Vec3> coeff = op_->active_coeff();  // with the clear-side refits
  for (const Crossing& x : crossings_) {
    if (op_->uses_alternate(x.cell) != x.alternate) continue;  // inactive entry
    Real j = 0.0;
    for (Index q = x.begin; q < x.end; ++q) j += weight_[q] * jumps[slot_[q]];
    if (!theta.empty()) j *= theta[static_cast<std::size_t>(x.entry)];
    grad[x.cell] += coeff[x.entry] * j;
  }
}

}  // namespace frazil::fluid
