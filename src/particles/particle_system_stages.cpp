// The stages of ParticleSystem::solve_velocities / commit (particle_system.hpp): each one
// calls the kernels of one file and owns no physics of its own.

#include <algorithm>

#include <cmath>
#include <limits>
#include <sstream>
#include "particles/parallel.hpp"

#include "core/error.hpp"
#include "particles/boundary_interactions.hpp"
#include "particles/contact/operators.hpp"
#include "particles/particle_system.hpp"

namespace frazil::particles {

Real ParticleSystem::contact_tolerance() const {
  return config_.tolerance_absolute > 0 ? config_.tolerance_absolute
                                        : config_.tolerance_relative * r_min_;
}

void ParticleSystem::resize_work_arrays() {
  const auto n = static_cast<std::size_t>(store_.size());
  fluid_.resize(n);
  k_drag_.resize(n);
  m_eff_.resize(n);
  k_cap_.resize(n);
  inv_contact_mass_.resize(n);
  f_other_.resize(n);
  v_hat_.resize(n);
  free_drag_impulse_.resize(n);
  v_new_.resize(n);
  drag_impulse_.resize(n);
  contact_force_.resize(n);
  plane_reaction_.assign(planes_.size(), Vec3::Zero());
  const auto r = store_.radius();
  r_min_ = r.empty() ? 0 : *std::min_element(r.begin(), r.end());
  r_max_ = r.empty() ? 0 : *std::max_element(r.begin(), r.end());
}

void ParticleSystem::sample_fluid(const FluidProvider& fluid, std::span<const Index> host_cells) {
  fluid.sample(store_.position(), host_cells, fluid_);
}

void ParticleSystem::compute_forces(Real rho_fluid, Real dt) {
  effective_masses(config_.added_mass_coefficient, rho_fluid, store_.radius(), store_.mass(),
                   m_eff_);
  const bool cap = config_.drag == DragLaw::paper && config_.paper_cd_cap;
  for (std::size_t p = 0; p < k_cap_.size(); ++p)
    k_cap_[p] = cap ? config_.cd_cap_factor * m_eff_[p] / dt : 0;
  drag_coefficients(config_.drag, store_.radius(), store_.velocity(), fluid_, rho_fluid, k_cap_,
                    k_drag_);
  body_forces(config_.buoyancy, config_.gravity, rho_fluid, store_.radius(), store_.mass(), fluid_,
              f_other_);
}

void ParticleSystem::integrate_a_priori(Real dt) {
  a_priori_velocities(config_.integrator, dt, store_.velocity(), store_.state(), fluid_, f_other_,
                      k_drag_, m_eff_, config_.dim,
                      APrioriArrays{v_hat_, free_drag_impulse_, inv_contact_mass_});
}

void ParticleSystem::find_candidates(Real dt, StepReport& report) {
  Real v_max = 0;
  for (const Vec3& v : v_hat_) v_max = std::max(v_max, v.norm());
  const Real delta = config_.detection_distance > 0
                         ? config_.detection_distance
                         : std::max(2 * dt * v_max, config_.detection_min_relative * r_min_);
  report.v_max = v_max;
  report.detection_distance = delta;
  report.substep_advised = 2 * dt * v_max > r_min_;
  candidates_.clear();
  if (store_.empty()) return;
  grid_.build(store_.position(), 2 * r_max_ + delta, config_.dim);
  find_pair_candidates(grid_, store_.position(), store_.radius(), delta, candidates_);
  find_plane_candidates(planes_, store_.position(), store_.radius(), store_.state(), delta,
                        candidates_, report.outside_domain);
  if (faces_ != nullptr)
    faces_->find_contacts(store_.position(), store_.radius(), delta, candidates_.boundary);
}

void ParticleSystem::assemble_constraints(Real dt, StepReport& report) {
  const contact::AssemblyReport a =
      contact::assemble_problem(candidates_, store_.id(), inv_contact_mass_, v_hat_, dt,
                                config_.baumgarte, contact_tolerance(), problem_);
  report.initial_overlaps = a.initial_overlaps;
  report.max_initial_overlap = a.max_initial_overlap;
  report.n_rows = problem_.n_rows();
}

void ParticleSystem::warm_start(StepReport& report) {
  lambda_.assign(static_cast<std::size_t>(problem_.n_rows()), 0);
  phi_.assign(lambda_.size(), 0);
  if (config_.warm_start) report.warm_started = cache_.lookup(problem_.rows.key, lambda_);
}

void ParticleSystem::solve_contacts(StepReport& report) {
  contact::SolverOptions opt;
  opt.kind = config_.solver;
  opt.tolerance = contact_tolerance();
  opt.max_iterations = config_.max_iterations;
  opt.uzawa_step = config_.uzawa_step;
  opt.pgs_relaxation = config_.pgs_relaxation;
  const contact::SolverResult res = contact::solve(problem_, opt, lambda_, v_new_, phi_);
  report.iterations = res.iterations;
  report.residual = res.residual();
  report.tolerance = opt.tolerance;
  report.converged = res.converged;
  report.n_active = static_cast<Index>(
      std::count_if(lambda_.begin(), lambda_.end(), [](Real l) { return l > 0; }));
  cache_.store(problem_.rows.key, lambda_);
  if (!res.converged && config_.fail_on_no_convergence) {
    std::ostringstream msg;
    msg << "particles: contact solver " << contact::solver_name(opt.kind) << " stopped at "
        << res.iterations << " iterations with residual " << res.residual() << " m > tolerance "
        << opt.tolerance << " m (" << problem_.n_rows() << " constraints)";
    throw RunError(msg.str());
  }
}

void ParticleSystem::compute_drag_impulses(Real dt) {
  contact::particle_contact_forces(problem_, lambda_, contact_force_);
  const auto v = store_.velocity();
  const auto st = store_.state();
  const auto n = static_cast<std::ptrdiff_t>(v.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    // J_D = m_eff (v^(n+1) - v^n) - dt (F_other + F_contact)   (method.md §4.4)
    drag_impulse_[p] =
        st[p] == ParticleState::free
            ? Vec3(m_eff_[p] * (v_new_[p] - v[p]) - dt * (f_other_[p] + contact_force_[p]))
            : Vec3(Vec3::Zero());
  }
}

void ParticleSystem::move_particles(Real dt) {
  auto x = store_.position();
  auto v = store_.velocity();
  const auto st = store_.state();
  const auto n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    if (st[p] != ParticleState::free) {
      v[p].setZero();
      continue;
    }
    v[p] = v_new_[p];
    x[p] += dt * v[p];  // X^(n+1) = X^n + dt v^(n+1) (Maury; method.md §3.4)
  }
}

void ParticleSystem::measure_overlap(StepReport& report) {
  const contact::ContactRows& r = problem_.rows;
  const auto x = store_.position();
  const auto rad = store_.radius();
  Real worst = 0;
  for (Index c = 0; c < r.size(); ++c) {
    Real overlap;
    if (r.j[c] != kInvalidIndex)
      overlap = rad[r.i[c]] + rad[r.j[c]] - (x[r.j[c]] - x[r.i[c]]).norm();
    else if (r.plane[c] != kInvalidIndex)
      overlap = rad[r.i[c]] - plane_distance(planes_[r.plane[c]], x[r.i[c]]);
    else
      overlap = -phi_[c];  // general face: the linearised value (conservative)
    worst = std::max(worst, overlap);
  }
  report.max_overlap = worst;
}

void ParticleSystem::record_contact_forces() {
  contact::record_network(problem_.rows, lambda_, store_.id(), store_.position(), store_.radius(),
                          network_);
  contact::plane_reactions(problem_.rows, lambda_, static_cast<Index>(planes_.size()),
                           plane_reaction_);
}

void ParticleSystem::apply_boundary_interactions(StepReport& report) {
  report.captured = mark_captured(problem_.rows, lambda_, phi_, contact_tolerance(), store_.state(),
                                  store_.velocity());
  report.escaped = mark_escaped(planes_, store_.position(), store_.state());
  if (faces_ != nullptr)
    report.escaped += faces_->mark_escaped(store_.position(), store_.radius(), store_.state());
  store_.remove_state(ParticleState::escaped);
  total_captured_ += report.captured;
  total_escaped_ += report.escaped;
}

std::vector<Index> ParticleSystem::reorder_by_cell() {
  std::vector<Index> perm;
  if (store_.empty()) return perm;
  const auto r = store_.radius();
  const Real r_max = *std::max_element(r.begin(), r.end());
  CellGrid grid;
  grid.build(store_.position(), 2 * r_max, config_.dim);
  perm = grid.order();
  store_.reorder(perm);
  return perm;
}

InputCheck ParticleSystem::inspect_input() const {
  InputCheck check;
  if (store_.empty()) return check;
  const auto r = store_.radius();
  const Real r_max = *std::max_element(r.begin(), r.end());
  const Real r_min = *std::min_element(r.begin(), r.end());
  const Real tol = config_.tolerance_absolute > 0 ? config_.tolerance_absolute
                                                  : config_.tolerance_relative * r_min;
  CellGrid grid;
  grid.build(store_.position(), 2 * r_max, config_.dim);
  ContactCandidates cand;
  find_pair_candidates(grid, store_.position(), r, -tol, cand);
  check.overlapping_pairs = cand.n_pairs();
  for (Real g : cand.pair_gap) check.max_overlap = std::max(check.max_overlap, -g);
  find_plane_candidates(planes_, store_.position(), r, store_.state(), -tol, cand,
                        check.outside_domain);
  for (const BoundaryContact& b : cand.boundary)
    check.max_overlap = std::max(check.max_overlap, -b.gap);
  return check;
}

}  // namespace frazil::particles
