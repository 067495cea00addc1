// The particle stage of CoupledSystem::step (coupled_step.hpp, method.md §4.8 step 5): the
// particle step of particle_system.hpp (forces, contact projection, move, boundary
// interactions) with the fluid frozen at u^(n+1), sub-stepped when 2 dt v_max > r_min, the drag
// impulses summed by particle id over the sub-steps; after each sub-step, a particle with a
// non-finite position or velocity, or lost outside the mesh, stops the run (particle_faults.hpp).

#include "coupling/coupled_step.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "coupling/particle_faults.hpp"

namespace frazil::coupling {

void CoupledSystem::step_particles(Real dt, CoupledStepReport& r) {
  const auto& st = particles_->store();
  for (Vec3& j : j_by_id_) j.setZero();
  if (st.empty()) return;
  const int n_sub = substeps_for(dt);
  const Real h = dt / n_sub;
  r.substeps = n_sub;
  for (int s = 0; s < n_sub && !st.empty(); ++s) {
    if (s > 0) {
      locate();
      stop_if_thrown(particle_speeds(), h);
    }
    sample_fluid();
    particles::StepReport pr = particles_->solve_velocities(provider_, h, host_);
    ids_.scatter_add(particles_->drag_impulse(), j_by_id_);
    particles_->commit(h, pr);
    sync_particle_ids();  // escaped particles were removed
    check_particles();
    mark_particles_in_contact();
    add_substep_report(pr, r);
  }
}

// RunError naming the step (counted from the run's start), its end time and the first faulty
// particle.
void CoupledSystem::check_particles() const {
  const auto& st = particles_->store();
  const std::optional<ParticleFault> fault =
      find_particle_fault(st.position(), st.velocity(), ids_.ids(), host_by_id_, locator_);
  if (fault)
    throw RunError(fmt::format("coupling: step {} (t = {:.6g} s): {}", steps_ + 1, fluid_->time(),
                               describe(*fault)));
}

CoupledSystem::ParticleSpeeds CoupledSystem::particle_speeds() const {
  const auto& st = particles_->store();
  ParticleSpeeds s;
  for (Index p = 0; p < st.size(); ++p) {
    const Real v = st.velocity()[p].norm();
    if (v > s.particle) {
      s.particle = v;
      s.fastest = p;
    }
    const Real u = interp_.at(st.position()[p], host_[p]).norm();
    if (u > s.fluid) {
      s.fluid = u;
      s.fastest_fluid = p;
    }
    s.r_min = std::min(s.r_min, st.radius()[p]);
  }
  return s;
}

// Sub-steps so that no particle moves more than half the smallest radius in one:
// ceil(2 dt v_max / r_min), v_max over the particle velocities and the fluid velocities at the
// particles, at most max_substeps. Needing more than four times that stops the run: the contact
// detection distance 2 h v would span the packing and the candidate pairs grow as N^2 (a 3D run
// grew past 10 GB so).
int CoupledSystem::substeps_for(Real dt) const {
  if (!params_.substepping) return 1;
  const auto& st = particles_->store();
  if (st.empty()) return 1;
  const ParticleSpeeds s = particle_speeds();
  const Real v_max = std::max(s.particle, s.fluid);
  const Real needed = std::ceil(2 * dt * v_max / s.r_min);
  if (needed > 4.0 * params_.max_substeps) {
    const Index p = s.particle >= s.fluid ? s.fastest : s.fastest_fluid;
    const Vec3& x = st.position()[p];
    throw RunError(fmt::format(
        "coupling: step {} (t = {:.6g} s): {}particle {} at ({:.6g}, {:.6g}, {:.6g}) m moves "
        "at {:.4g} m/s and needs {:.4g} particle sub-steps (at most {}; a particle moves at most "
        "half the smallest radius, {:.4g} m, in one): time.dt is too long for this flow, or the "
        "flow has diverged there",
        steps_ + 1, fluid_->time(), s.particle >= s.fluid ? "" : "the fluid at ",
        ids_.ids()[static_cast<std::size_t>(p)], x[0], x[1], x[2], v_max, needed,
        params_.max_substeps, s.r_min / 2));
  }
  const int n = static_cast<int>(needed);
  if (n > params_.max_substeps) stop_if_thrown(s, dt / params_.max_substeps);
  return std::clamp(n, 1, params_.max_substeps);
}

// A thrown particle would make its contact detection distance (2 h v) span the packing, and
// the candidate pairs grow as N^2: the run stops naming it instead.
void CoupledSystem::stop_if_thrown(const ParticleSpeeds& s, Real h) const {
  if (!(2 * h * s.particle > s.r_min && s.particle > 10 * s.fluid)) return;
  const Vec3& x = particles_->store().position()[s.fastest];
  throw RunError(fmt::format(
      "coupling: step {} (t = {:.6g} s): particle {} at ({:.6g}, {:.6g}, {:.6g}) m moves at "
      "{:.4g} m/s, over 10 times the fastest fluid at any particle ({:.4g} m/s), more than half "
      "the smallest radius in a particle sub-step of {:.4g} s (at most {} per step): a contact "
      "or boundary response threw it",
      steps_ + 1, fluid_->time(), ids_.ids()[static_cast<std::size_t>(s.fastest)], x[0], x[1], x[2],
      s.particle, s.fluid, h, params_.max_substeps));
}

// The particles with an active contact (lambda > 0) in the last projection, by id: they take
// the contact form of c~_p in the next step (coupled_step_closures.cpp).
void CoupledSystem::mark_particles_in_contact() {
  std::fill(contact_by_id_.begin(), contact_by_id_.end(), 0);
  const particles::contact::ContactForceNetwork& net = particles_->contact_network();
  for (Index c = 0; c < net.size(); ++c) {
    if (!(net.force[c] > 0)) continue;
    contact_by_id_[net.id_i[c]] = 1;
    if (net.id_j[c] != kInvalidIndex) contact_by_id_[net.id_j[c]] = 1;
  }
}

// Contact iterations summed, overlaps the worst, escapes counted over the sub-steps.
void CoupledSystem::add_substep_report(const particles::StepReport& pr, CoupledStepReport& r) {
  r.contact_iterations += pr.iterations;
  r.contacts_converged = r.contacts_converged && pr.converged;
  r.max_overlap = std::max(r.max_overlap, pr.max_overlap);
  r.escaped_now += pr.escaped;
}

}  // namespace frazil::coupling
