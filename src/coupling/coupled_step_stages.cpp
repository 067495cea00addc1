// The short stages of CoupledSystem::step (coupled_step.hpp, method.md §4.8); the closures and
// the particle step have files of their own (coupled_step_closures.cpp,
// coupled_step_particles.cpp). Each stage calls the kernels of one file.

#include "coupling/coupled_step.hpp"

#include "coupling/particle_measure.hpp"

namespace frazil::coupling {

// For memory locality (method.md §4.8), every reorder_interval steps.
void CoupledSystem::sort_by_cell() {
  if (params_.reorder_interval > 0 && steps_ > 0 && steps_ % params_.reorder_interval == 0)
    particles_->reorder_by_cell();
}

// The id map follows the store; the arrays by id grow with its ids.
void CoupledSystem::sync_particle_ids() {
  ids_.sync(particles_->store());
  ids_.fit(host_by_id_, kInvalidIndex);
  ids_.fit(j_by_id_, Vec3::Zero());
  ids_.fit(contact_by_id_, 0);
}

// Host cell of each particle: a walk from its last host, a global search if the walk fails.
void CoupledSystem::locate() {
  sync_particle_ids();
  const auto x = particles_->store().position();
  host_.resize(static_cast<std::size_t>(ids_.size()));
  for (Index p = 0; p < ids_.size(); ++p) {
    const Index id = ids_.id(p);
    Index h = host_by_id_[id];
    if (h == kInvalidIndex || !locator_.contains(h, x[p])) h = locator_.locate_from(x[p], h);
    if (h == kInvalidIndex) h = locator_.locate(x[p]);
    host_by_id_[id] = h;
    host_[p] = h;
  }
}

// New particles from each injector in turn, for the volume fed through its patch this step
// (injection.hpp); a later injector avoids the particles of the earlier ones.
void CoupledSystem::inject(Real dt, CoupledStepReport& r) {
  if (injectors_.empty()) return;  // the hosts are current: nothing to locate again
  for (Injector& injector : injectors_) {
    const InjectionParams& ip = injector.params();
    const Real q = injector.site().inflow(*fluid_);  // m^3/s, m^2/s per unit depth in 2D
    const auto& st = particles_->store();
    const std::vector<NewParticle> add =
        injector.inject(fluid_->time(), dt, q, st.position(), st.radius());
    const Real rho_eff = particles::effective_density(ip.ice_density, density_fluid_, ip.porosity);
    for (const NewParticle& np : add) add_particle(np.x, np.radius, rho_eff, ip.porosity);
    r.injected_now += static_cast<Index>(add.size());
  }
  locate();  // the new particles join the host cells and the id map
}

// Solid fraction and weights w_pc (solid_fraction.hpp), and the order they refer to.
void CoupledSystem::deposit(CoupledStepReport& r) {
  const auto& st = particles_->store();
  const DepositionReport d = deposition_->deposit(st.position(), st.radius(), host_);
  deposit_order_ = ids_;
  scale_.resize(host_.size());
  for (std::size_t p = 0; p < host_.size(); ++p)
    scale_[p] = depth_factor(st.radius()[p], mesh_->dim());
  r.capped_cells = d.capped_cells;
  r.max_alpha = d.max_alpha;
  r.particle_measure = d.particle_measure;
  r.deposited_measure = d.deposited;
}

// The lagged drag impulses J*_p, linearised, as the fluid's momentum source (§4.4).
void CoupledSystem::build_fluid_source(Real dt) {
  deposit_order_.gather(j_by_id_, j_work_);
  u_lin_ = fluid_->velocity();
  exchange_.build_source(*deposition_, j_work_, c_tilde_, scale_, u_lin_, dt);
  fluid_->set_momentum_source(exchange_.explicit_source(), exchange_.implicit_coefficient());
  fluid_->set_viscosity_field(mu_field_);
  if (params_.mode == CouplingMode::paper) fluid_->set_porous_sink(inv_k_, forch_);
}

// One fluid step; the impulse the fluid received is recorded for the exchange.
void CoupledSystem::solve_fluid(Real dt, CoupledStepReport& r) {
  const fluid::StepReport fr = fluid_->step(dt);
  exchange_.record_fluid_impulse(fluid_->velocity(), dt);
  r.time = fluid_->time();
  r.outer_iterations = fr.outer_iterations;
  r.fluid_converged = fr.converged;
  if (!fr.iterations.empty()) {
    const fluid::IterationReport& it = fr.last();
    r.residual_u = it.momentum_residual[0];
    r.residual_v = it.momentum_residual[1];
    r.residual_w = it.momentum_residual[2];
    r.residual_continuity = it.continuity;
  }
}

// The fluid the particles will see: u^(n+1) and the total pressure gradient grad p + rho g.
void CoupledSystem::interpolate() {
  interp_.update(fluid_->velocity());
  const fluid::GradientField& gp = fluid_->pressure_gradient();
  const Vec3 g = particles_->config().gravity;
  for (std::size_t c = 0; c < grad_p_total_.size(); ++c)
    grad_p_total_[c] = (c < gp.size() ? gp[c] : Vec3::Zero()) + density_fluid_ * g;
}

// Newton's third law on the impulses of the step, by the deposition weights (§4.4).
void CoupledSystem::settle_exchange(CoupledStepReport& r) {
  deposit_order_.gather(j_by_id_, j_work_);
  exchange_.settle(*deposition_, j_work_, scale_);
  r.balance_error = exchange_.balance().relative_error();
}

}  // namespace frazil::coupling
