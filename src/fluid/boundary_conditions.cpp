#include "fluid/boundary_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace frazil::fluid {

PatchBc PatchBc::velocity_inlet(VelocityProfile profile) {
  PatchBc bc;
  bc.type = BcType::velocity_inlet;
  bc.velocity = std::move(profile);
  return bc;
}
PatchBc PatchBc::uniform_inlet(const Vec3& velocity) {
  return velocity_inlet([velocity](const Vec3&, Real) { return velocity; });
}
PatchBc PatchBc::pressure_outlet(Real p) {
  PatchBc bc;
  bc.type = BcType::pressure_outlet;
  bc.pressure = p;
  return bc;
}
PatchBc PatchBc::pressure_inlet(Real p) {
  PatchBc bc;
  bc.type = BcType::pressure_inlet;
  bc.pressure = p;
  return bc;
}
PatchBc PatchBc::total_pressure_inlet(Real p0) {
  PatchBc bc;
  bc.type = BcType::total_pressure_inlet;
  bc.pressure = p0;
  return bc;
}
PatchBc PatchBc::pressure_outlet(PressureProfile p) {
  PatchBc bc = pressure_outlet(0.0);
  bc.pressure_profile = std::move(p);
  return bc;
}
PatchBc PatchBc::pressure_inlet(PressureProfile p) {
  PatchBc bc = pressure_inlet(0.0);
  bc.pressure_profile = std::move(p);
  return bc;
}
PatchBc PatchBc::total_pressure_inlet(PressureProfile p0) {
  PatchBc bc = total_pressure_inlet(0.0);
  bc.pressure_profile = std::move(p0);
  return bc;
}
PatchBc PatchBc::no_slip_wall() {
  return PatchBc{};
}
PatchBc PatchBc::moving_wall(const Vec3& wall_velocity) {
  PatchBc bc;
  bc.velocity = [wall_velocity](const Vec3&, Real) { return wall_velocity; };
  return bc;
}
PatchBc PatchBc::symmetry() {
  PatchBc bc;
  bc.type = BcType::symmetry;
  return bc;
}

PatchBc parabolic_inlet(const mesh::Mesh& mesh, std::string_view patch, Real mean_speed) {
  const mesh::Patch* p = mesh.find_patch(patch);
  if (p == nullptr || p->size == 0) {
    throw InputError("parabolic inlet: no (non-empty) patch named '" + std::string(patch) + "'");
  }
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (Index f = p->start; f < p->start + p->size; ++f) {
    for (const Index q : mesh.face_points(f)) {
      lo = lo.cwiseMin(mesh.points()[q]);
      hi = hi.cwiseMax(mesh.points()[q]);
    }
  }
  const Vec3 n_in = -mesh.face_area_vector(p->start).normalized();
  const int dim = mesh.dim();
  return PatchBc::velocity_inlet([=](const Vec3& x, Real) {
    Real shape = 1.0;
    for (int k = 0; k < dim; ++k) {
      const Real extent = hi[k] - lo[k];
      if (extent <= 1e-12 * (1.0 + std::abs(hi[k]))) continue;  // the normal direction
      const Real s = (x[k] - lo[k]) / extent;
      shape *= 6.0 * s * (1.0 - s);
    }
    return Vec3(mean_speed * shape * n_in);
  });
}

BoundaryConditions::BoundaryConditions(const mesh::Mesh& mesh) : mesh_(&mesh) {
  for (const auto& patch : mesh.patches()) {
    switch (patch.kind) {
      case mesh::PatchKind::inlet:
        by_patch_.push_back(PatchBc::uniform_inlet(Vec3::Zero()));
        break;
      case mesh::PatchKind::outlet:
        by_patch_.push_back(PatchBc::pressure_outlet(0.0));
        break;
      case mesh::PatchKind::wall:
        by_patch_.push_back(PatchBc::no_slip_wall());
        break;
      case mesh::PatchKind::symmetry:
        by_patch_.push_back(PatchBc::symmetry());
        break;
    }
  }
}

Index BoundaryConditions::patch_index(std::string_view name) const {
  const auto& patches = mesh_->patches();
  for (std::size_t k = 0; k < patches.size(); ++k) {
    if (patches[k].name == name) return static_cast<Index>(k);
  }
  std::string valid;
  for (const auto& p : patches) valid += (valid.empty() ? "" : ", ") + p.name;
  throw InputError("fluid boundary condition: unknown patch '" + std::string(name) +
                   "' (patches: " + valid + ")");
}

void BoundaryConditions::set(std::string_view patch, PatchBc bc) {
  if (bc.type == BcType::velocity_inlet && !bc.velocity) {
    throw InputError("fluid boundary condition on '" + std::string(patch) +
                     "': velocity inlet without a velocity profile");
  }
  by_patch_[static_cast<std::size_t>(patch_index(patch))] = std::move(bc);
}

bool BoundaryConditions::pressure_is_floating() const {
  for (std::size_t k = 0; k < by_patch_.size(); ++k) {
    const BcType t = by_patch_[k].type;
    if ((t == BcType::pressure_outlet || t == BcType::pressure_inlet ||
         t == BcType::total_pressure_inlet) &&
        mesh_->patches()[k].size > 0) {
      return false;
    }
  }
  return true;
}

BoundaryFaceData evaluate_boundary(const mesh::Mesh& mesh, const BoundaryConditions& bcs, Real t) {
  const Index nb = mesh.n_boundary_faces();
  const Index ni = mesh.n_internal_faces();
  BoundaryFaceData d;
  d.velocity_kind.assign(static_cast<std::size_t>(nb), FaceVelocityBc::dirichlet);
  d.pressure_fixed.assign(static_cast<std::size_t>(nb), 0);
  d.velocity.assign(static_cast<std::size_t>(nb), Vec3::Zero());
  d.pressure.assign(static_cast<std::size_t>(nb), 0.0);
  d.total_pressure_face.assign(static_cast<std::size_t>(nb), 0);
  d.total_pressure.assign(static_cast<std::size_t>(nb), 0.0);
  for (Index k = 0; k < bcs.n_patches(); ++k) {
    const mesh::Patch& patch = mesh.patches()[static_cast<std::size_t>(k)];
    const PatchBc& bc = bcs.of_patch(k);
    for (Index f = patch.start; f < patch.start + patch.size; ++f) {
      const auto fb = static_cast<std::size_t>(f - ni);
      switch (bc.type) {
        case BcType::velocity_inlet:
        case BcType::wall:
          d.velocity_kind[fb] = FaceVelocityBc::dirichlet;
          d.velocity[fb] = bc.velocity ? bc.velocity(mesh.face_centroid(f), t) : Vec3::Zero();
          break;
        case BcType::pressure_outlet:
        case BcType::pressure_inlet:
          d.velocity_kind[fb] = FaceVelocityBc::zero_gradient;
          d.pressure_fixed[fb] = 1;
          d.pressure[fb] =
              bc.pressure_profile ? bc.pressure_profile(mesh.face_centroid(f), t) : bc.pressure;
          break;
        case BcType::total_pressure_inlet:
          d.velocity_kind[fb] = FaceVelocityBc::zero_gradient;
          d.pressure_fixed[fb] = 1;
          d.total_pressure_face[fb] = 1;
          d.total_pressure[fb] =
              bc.pressure_profile ? bc.pressure_profile(mesh.face_centroid(f), t) : bc.pressure;
          d.pressure[fb] = d.total_pressure[fb];
          break;
        case BcType::symmetry:
          d.velocity_kind[fb] = FaceVelocityBc::symmetry;
          break;
      }
    }
  }
  return d;
}

Real boundary_velocity_scale(const BoundaryFaceData& b, Real density) {
  Real speed = 0, p_low = 0, p_high = 0;
  bool any_pressure = false;
  auto add_pressure = [&](Real p) {
    p_low = any_pressure ? std::min(p_low, p) : p;
    p_high = any_pressure ? std::max(p_high, p) : p;
    any_pressure = true;
  };
  for (std::size_t k = 0; k < b.velocity_kind.size(); ++k) {
    if (b.velocity_kind[k] == FaceVelocityBc::dirichlet)
      speed = std::max(speed, b.velocity[k].norm());
    if (b.pressure_fixed[k] != 0) add_pressure(b.pressure[k]);
    if (k < b.total_pressure_face.size() && b.total_pressure_face[k] != 0)
      add_pressure(b.total_pressure[k]);
  }
  if (p_high > p_low) speed = std::max(speed, std::sqrt(2 * (p_high - p_low) / density));
  return speed;
}

void require_zero_net_flux_if_closed(const mesh::Mesh& mesh, const BoundaryFaceData& boundary,
                                     Real t) {
  const Index ni = mesh.n_internal_faces();
  Real net = 0.0, gross = 0.0, inflow = 0.0;
  for (std::size_t fb = 0; fb < boundary.pressure_fixed.size(); ++fb) {
    if (boundary.pressure_fixed[fb]) return;  // open: the outlet takes the difference
    if (boundary.velocity_kind[fb] != FaceVelocityBc::dirichlet) continue;
    const Real q = boundary.velocity[fb].dot(mesh.face_area_vector(ni + static_cast<Index>(fb)));
    net += q;
    gross += std::abs(q);
    inflow += std::max(-q, 0.0);
  }
  if (std::abs(net) <= 1e-8 * gross) return;
  std::ostringstream msg;
  msg << "fluid boundary conditions: the domain is closed (no pressure outlet or pressure inlet) "
         "but its boundary velocities carry a net volume flux of "
      << -net << (mesh.dim() == 2 ? " m^2/s" : " m^3/s") << " into it (inflow " << inflow
      << ", outflow " << inflow + net << ") at t = " << t
      << " s; an incompressible flow needs zero: add an outlet or balance the inlets";
  throw InputError(msg.str());
}

}  // namespace frazil::fluid
