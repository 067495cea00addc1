#pragma once
// The coupled time step (method.md §4.8, architecture.md "Coupling and the time step").
// CoupledSystem::step lists the stages in order, each timed as one phase of timers() and each
// calling the kernels of one file; it holds no maths itself:
//
//   sort by cell          particles re-sorted by cell every reorder_interval steps
//   locate                host cells of the particles (mesh point-locator walk)
//   inject                new particles through the injectors' patches (injection.hpp), each
//                         injector in turn, fed by its own patch's inflow; velocity = local
//                         fluid velocity; removal at escape planes happens in the particle step
//   deposit               solid fraction and weights w_pc (solid_fraction.hpp)
//   closures              closure alpha (2D->3D mapping), mixture viscosity, porous sink
//                         (paper mode); fluid sampled at the particles, k_p and c~_p
//   fluid source          drag-reaction source, semi-implicit (momentum_exchange.hpp)
//   fluid solve           FluidSolver::step(dt) with mu, sink and source; impulse recorded
//   interpolate           u^(n+1), grad p + rho g for the particles (interpolation.hpp)
//   particles + contacts  forces, contact projection with effective masses, move, boundary
//                         interactions (particle_system.hpp), sub-cycled with the fluid frozen
//                         when 2 dt v_max > r_min; drag impulses summed over sub-steps;
//                         a particle non-finite or lost outside the mesh after a sub-step
//                         stops the run (RunError naming step, time, particle id, quantity,
//                         value and position; particle_faults.hpp)
//   exchange              Newton's third law: owed impulse carried to the next step
//
// The step's report holds what the stages measured (counts, overlaps, iterations, residuals,
// balance); the monitors of a case (filter_monitors.hpp) read the system after the step.
// Short stages: coupled_step_stages.cpp; closures: coupled_step_closures.cpp; the particle
// stage: coupled_step_particles.cpp.
//
// The fluid is solved before the particles (architecture.md), with the drag impulses of the
// previous particle step linearised in the fluid velocity (single pass, one-step lag; the
// cumulative exchanged momentum balances to round-off, momentum_exchange.hpp). What is carried
// from one step to the next is kept by particle id (particle_id_map.hpp).

#include <memory>
#include <optional>
#include <vector>

#include "core/phase_timers.hpp"
#include "coupling/coupled_fluid_provider.hpp"
#include "coupling/coupling_params.hpp"
#include "coupling/injection.hpp"
#include "coupling/interpolation.hpp"
#include "coupling/momentum_exchange.hpp"
#include "coupling/particle_id_map.hpp"
#include "coupling/solid_fraction.hpp"
#include "fluid/fluid_solver.hpp"
#include "mesh/point_locator.hpp"
#include "particles/particle_system.hpp"

namespace frazil::coupling {

struct CoupledStepReport {
  Real time = 0;
  Real dt = 0;
  int substeps = 1;
  // fluid
  int outer_iterations = 0;
  bool fluid_converged = true;
  Real residual_u = 0, residual_v = 0, residual_w = 0, residual_continuity = 0;
  // particles
  int contact_iterations = 0;  // summed over sub-steps
  bool contacts_converged = true;
  Real max_overlap = 0;  // m, max over sub-steps
  Index injected_now = 0, escaped_now = 0;
  Index adapter_failures = 0;  // drag_adapter could not reach k_p (counted)
  // solid fraction
  Index capped_cells = 0;
  Real max_alpha = 0;
  Real particle_measure = 0, deposited_measure = 0;
  // exchange
  Real balance_error = 0;  // ExchangeBalance::relative_error()
};

class CoupledSystem {
 public:
  // fluid, particles and mesh must outlive the system. Injectors: none, one or several, each on
  // its own patch with its own generator and budget, called in this order every step.
  // InputError if two injectors have the same non-empty name, or from an injector's checks.
  CoupledSystem(const mesh::Mesh& mesh, fluid::FluidSolver& fluid,
                particles::ParticleSystem& particles, const CouplingParams& params,
                std::vector<InjectionParams> injections = {});
  ~CoupledSystem();

  // RunError when the step fails: the fluid diverges (fluid_solver.hpp), a particle ends a
  // sub-step non-finite or outside the mesh (particle_faults.hpp).
  CoupledStepReport step(Real dt);

  const SolidFraction& solid_fraction() const { return *deposition_; }
  const std::vector<Real>& closure_alpha() const { return alpha_closure_; }
  const std::vector<Real>& viscosity() const { return mu_field_; }
  const MomentumExchange& exchange() const { return exchange_; }
  const VelocityInterpolator& interpolator() const { return interp_; }
  const mesh::PointLocator& locator() const { return locator_; }
  Index injected() const { return injected_; }
  // The injectors, in the order given.
  const std::vector<Injector>& injectors() const { return injectors_; }
  Index escaped() const { return particles_->total_escaped(); }
  const CouplingParams& params() const { return params_; }
  // Particle ids <-> store positions, in step with the store at the end of each step.
  const ParticleIdMap& particle_ids() const { return ids_; }
  // Host cell of the particle with this id (kInvalidIndex if unknown).
  Index host_of_id(Index id) const;
  // By particle id: host cell at the last location, drag impulse over the last step (N s;
  // summed over sub-steps).
  std::span<const Index> host_by_id() const { return host_by_id_; }
  std::span<const Vec3> drag_impulse_by_id() const { return j_by_id_; }
  // Wall time per stage, named as in the list above.
  const PhaseTimers& timers() const { return timers_; }
  // Adds one particle (velocity = local fluid velocity if `velocity` is empty), counts it as
  // injected. Returns its index.
  Index add_particle(const Vec3& x, Real radius, Real density_effective, Real porosity,
                     std::optional<Vec3> velocity = std::nullopt);

  // What carries from one step to the next (checkpoints; coupled_step_state.cpp): by particle
  // id the host cell, the drag impulse of the last step (the lagged J*) and the contact flag;
  // the total pressure gradient the particles see; the paper mode's sink coefficients (kept
  // while no particle is in the domain); the exchange's owed impulse and balance; the
  // injectors (one state each, in order); the counts. The fluid and the particles are restored
  // on their own.
  struct CarriedState {
    std::vector<Index> host_by_id;
    std::vector<Vec3> drag_impulse_by_id;
    std::vector<char> contact_by_id;
    std::vector<Vec3> grad_p_total;
    std::vector<Real> inv_permeability, forchheimer;
    std::vector<Vec3> owed_impulse;
    ExchangeBalance balance;
    std::vector<Injector::State> injectors;
    Index injected = 0, adapter_failures = 0;
    long steps = 0;
  };
  CarriedState carried_state() const;
  // Continues from carried_state() of an earlier run, once the fluid and the particles have
  // been restored (the id map is read from the store, the interpolator from the fluid's
  // velocity). InputError naming the array of a wrong size, or the counts of injector states
  // and injectors when they differ.
  void restore(const CarriedState& state);

 private:
  // The stages of step(), in order.
  void sort_by_cell();
  void locate();
  void inject(Real dt, CoupledStepReport& r);
  void deposit(CoupledStepReport& r);
  void update_closures(Real dt);
  void build_fluid_source(Real dt);
  void solve_fluid(Real dt, CoupledStepReport& r);
  void interpolate();
  void step_particles(Real dt, CoupledStepReport& r);
  void settle_exchange(CoupledStepReport& r);
  // Parts of the closures stage (coupled_step_closures.cpp).
  void update_cell_closures();
  void sample_fluid();  // per-particle FluidSample and drag coefficient k_p
  void linearise_drag(Real dt);
  // Parts of the particle stage (coupled_step_particles.cpp).
  struct ParticleSpeeds {
    Real particle = 0;        // the fastest particle's speed
    Index fastest = 0;        // its store index
    Real fluid = 0;           // the fastest fluid velocity at any particle
    Index fastest_fluid = 0;  // the store index of that particle
    Real r_min = 1e300;       // the smallest radius
  };
  ParticleSpeeds particle_speeds() const;
  int substeps_for(Real dt) const;
  // RunError when the fastest particle moves more than half the smallest radius in a sub-step h
  // and over ten times faster than the fluid: a contact or boundary response threw it.
  void stop_if_thrown(const ParticleSpeeds& s, Real h) const;
  void check_particles() const;  // RunError for the first faulty particle
  void mark_particles_in_contact();
  static void add_substep_report(const particles::StepReport& pr, CoupledStepReport& r);
  void sync_particle_ids();  // the id map follows the store; arrays by id grow with it

  const mesh::Mesh* mesh_;
  fluid::FluidSolver* fluid_;
  particles::ParticleSystem* particles_;
  CouplingParams params_;
  mesh::PointLocator locator_;
  VelocityInterpolator interp_;
  std::unique_ptr<SolidFraction> deposition_;
  MomentumExchange exchange_;
  CoupledFluidProvider provider_;
  std::vector<Injector> injectors_;
  Real density_fluid_ = 0, mu_fluid_ = 0;
  // cell fields
  std::vector<Real> alpha_closure_, mu_field_, inv_k_, forch_;
  std::vector<Vec3> grad_p_total_;
  fluid::VectorField u_lin_;
  // particle ids <-> store positions: now, and at deposition (the order of the weights w_pc)
  ParticleIdMap ids_, deposit_order_;
  // by particle id
  std::vector<Index> host_by_id_;
  std::vector<Vec3> j_by_id_;
  std::vector<char> contact_by_id_;
  // by store position
  std::vector<Index> host_;
  std::vector<Real> scale_, c_tilde_, k_;
  std::vector<Vec3> j_work_;
  Index injected_ = 0;
  long steps_ = 0;
  PhaseTimers timers_;
  Index adapter_failures_ = 0;
};

}  // namespace frazil::coupling
