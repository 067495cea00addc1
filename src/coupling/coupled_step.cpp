#include "coupling/coupled_step.hpp"

#include <string>

#include "core/error.hpp"
#include "particles/forces/drag_law.hpp"

namespace frazil::coupling {

CoupledSystem::CoupledSystem(const mesh::Mesh& mesh, fluid::FluidSolver& fluid,
                             particles::ParticleSystem& particles, const CouplingParams& params,
                             std::vector<InjectionParams> injections)
    : mesh_(&mesh),
      fluid_(&fluid),
      particles_(&particles),
      params_(params),
      locator_(mesh),
      interp_(mesh, params.interpolation),
      exchange_(mesh),
      provider_(locator_, interp_, fluid.params().density, fluid.params().viscosity) {
  params_.validate();
  // The MLS interpolator (interpolation.hpp) reads the cell values as centroid values and
  // anchors on them; at fluid.order >= 2 they are cell averages (the k-exact averaged basis of
  // mls_face_reconstruction.hpp), which the anchored form does not support (it would need the
  // approximant's average over the host cell): refused rather than an O(h^2) bias in silence.
  if (params_.interpolation == InterpolationKind::mls && fluid.params().order >= 2)
    throw InputError(
        "coupling: coupling.interpolation = \"mls\" reads the fluid's cell values as centroid "
        "values, but with fluid.order = " +
        std::to_string(fluid.params().order) +
        " they are cell averages; use fluid.order = 1 with mls, or interpolation \"taylor\" or "
        "\"host_cell\" with fluid.order >= 2");
  if (particles.config().dim != mesh.dim())
    throw InputError("coupling: particles.dim differs from the mesh dimension");
  const particles::DragLaw want = params_.mode == CouplingMode::consistent
                                      ? particles::DragLaw::schiller_naumann
                                      : particles::DragLaw::paper;
  if (particles.config().drag != want)
    throw InputError("coupling: mode '" + std::string(coupling_mode_name(params_.mode)) +
                     "' needs particles.drag = " + std::string(particles::drag_law_name(want)) +
                     " (consistent mode hands its blended k_p through Schiller–Naumann, "
                     "drag_adapter.hpp)");
  // The drag reads the cell velocities and the deposit's resistance is a steep implicit source:
  // the cells take the velocity of their face fluxes (fluid_params.hpp, method.md §2.3), where
  // that form exists (order 1, SIMPLE or PISO).
  if (fluid.params().order == 1 && fluid.params().algorithm != "simplec")
    fluid.set_cell_velocity_from_fluxes(true);
  deposition_ = std::make_unique<SolidFraction>(mesh, locator_, params_.deposition);
  for (std::size_t k = 0; k < injections.size(); ++k) {
    for (std::size_t j = 0; j < k; ++j)
      if (!injections[k].name.empty() && injections[k].name == injections[j].name)
        throw InputError("coupling: two injectors are named '" + injections[k].name + "'");
    injectors_.emplace_back(injections[k], InjectionSite(mesh, injections[k].patch));
  }
  density_fluid_ = fluid.params().density;
  mu_fluid_ = fluid.params().viscosity;
  const auto n = static_cast<std::size_t>(mesh.n_cells());
  alpha_closure_.assign(n, 0);
  mu_field_.assign(n, mu_fluid_);
  inv_k_.assign(n, 0);
  forch_.assign(n, 0);
  grad_p_total_.assign(n, Vec3::Zero());
  interp_.update(fluid.velocity());
  interpolate();
  injected_ = particles.store().size();
}

CoupledSystem::~CoupledSystem() = default;

// One coupled step: the stages in order (method.md §4.8), each timed as one phase.
CoupledStepReport CoupledSystem::step(Real dt) {
  if (!(dt > 0)) throw InputError("coupling: time step must be > 0");
  CoupledStepReport r;
  r.dt = dt;
  timers_.time("sort by cell", [&] { sort_by_cell(); });
  timers_.time("locate", [&] { locate(); });
  timers_.time("inject", [&] { inject(dt, r); });
  timers_.time("deposit", [&] { deposit(r); });
  timers_.time("closures", [&] { update_closures(dt); });
  timers_.time("fluid source", [&] { build_fluid_source(dt); });
  timers_.time("fluid solve", [&] { solve_fluid(dt, r); });
  timers_.time("interpolate", [&] { interpolate(); });
  timers_.time("particles + contacts", [&] { step_particles(dt, r); });
  timers_.time("exchange", [&] { settle_exchange(r); });
  r.adapter_failures = adapter_failures_;
  ++steps_;
  return r;
}

Index CoupledSystem::add_particle(const Vec3& x, Real radius, Real density_effective, Real porosity,
                                  std::optional<Vec3> velocity) {
  Index h = locator_.locate(x);
  if (h == kInvalidIndex) throw InputError("coupling: particle added outside the mesh");
  const Vec3 v = velocity ? *velocity : interp_.at(x, h);
  auto& st = particles_->store();
  const Index p =
      st.add(x, v, radius, particles::sphere_volume(radius) * density_effective, porosity);
  sync_particle_ids();
  host_by_id_[ids_.id(p)] = h;
  ++injected_;
  return p;
}

Index CoupledSystem::host_of_id(Index id) const {
  return id >= 0 && static_cast<std::size_t>(id) < host_by_id_.size() ? host_by_id_[id]
                                                                      : kInvalidIndex;
}

}  // namespace frazil::coupling
