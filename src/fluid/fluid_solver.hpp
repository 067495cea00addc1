#pragma once
// FluidSolver: incompressible Navier–Stokes on an unstructured Mesh, collocated cell-centred
// finite volumes with reconstruction of degree `order` (method.md §1, §2), coupled by SIMPLE
// (steady or transient) or PISO, BDF1/BDF2 in time.
//
// Usage (the coupling developer's view):
//   FluidSolver fluid(mesh, params, bcs);
//   fluid.set_initial_condition(u0, p0);             // optional, default rest
//   fluid.set_viscosity_field(mu);                   // mixture viscosity per cell [Pa s]
//   fluid.set_porous_sink(inv_K, beta);              // a_P += V (mu/K + beta |U|)
//   fluid.set_momentum_source(S_u, S_p);             // f = S_u - S_p u  [N/m^3]
//   fluid.set_porous_jump(zone.faces, {K, t, C2});   // filter medium: dp = R(u_n) u_n
//   fluid.set_porous_jumps({{"filter", f, p1}, {"valve", v, p2}});  // or several zones
//   StepReport r = fluid.step(dt);                   // or fluid.solve_steady()
//   fluid.velocity(), fluid.pressure(), fluid.face_mass_flux(), fluid.pressure_gradient()
//   fluid.flow_rate("outlet"), fluid.pressure_drop("inlet", "outlet")
// Stages: simple_solver.cpp / piso_solver.cpp hold the algorithms, one file per stage below.
// Divergence (NaN/Inf, residual growth by divergence_factor) throws frazil::RunError.

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "fluid/boundary_conditions.hpp"
#include "fluid/fields.hpp"
#include "fluid/fluid_params.hpp"
#include "fluid/fluid_state.hpp"
#include "fluid/fv_geometry.hpp"
#include "fluid/fv_pattern.hpp"
#include "fluid/gradient.hpp"
#include "fluid/mls_flux_correction.hpp"
#include "fluid/momentum_predictor.hpp"
#include "fluid/porous_jump.hpp"
#include "fluid/rhie_chow.hpp"
#include "fluid/step_report.hpp"
#include "fluid/tet_face_mean.hpp"
#include "linalg/linear_solver.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

using VectorFunction = std::function<Vec3(const Vec3& x)>;
using ScalarFunction = std::function<Real(const Vec3& x)>;

class FluidSolver {
 public:
  // Throws InputError for invalid params. The mesh must outlive the solver.
  FluidSolver(const mesh::Mesh& mesh, FluidParams params, BoundaryConditions bcs);
  ~FluidSolver();

  // --- set-up -------------------------------------------------------------------------------
  void set_boundary_condition(std::string_view patch, PatchBc bc);
  // Cell values (u: n_cells per component; p: n_cells). Face fluxes are interpolated.
  void set_initial_condition(const VectorField& u, const ScalarField& p);
  // Point values at cell centroids and face centroids (fluxes rho u(x_f) . S_f).
  void set_initial_condition(const VectorFunction& u, const ScalarFunction& p);
  // The level before the initial one (t0 - dt_old), so BDF2 starts without a BDF1 step.
  void set_previous_level(const VectorFunction& u, Real dt_old);
  void set_time(Real t) { state_.time = t; }

  // --- coupling inputs (sizes n_cells; throw InputError on size mismatch or bad values) ------
  void set_viscosity_field(std::span<const Real> mu);
  void set_porous_sink(std::span<const Real> inv_permeability, std::span<const Real> forchheimer);
  void set_momentum_source(const VectorField& explicit_source,
                           std::span<const Real> implicit_coefficient);
  // Porous jump zone on internal faces (porous_jump.hpp): p_up - p_down = (mu t/K) u_n
  // + 1/2 C2 rho t |u_n| u_n, mu = params().viscosity. Order 1 only: fluid.order >= 2 throws
  // InputError, as do bad params, an empty zone, boundary faces or a zone that does not
  // separate the domain. set_porous_jump makes `faces` the only zone (unnamed);
  // set_porous_jumps sets several named zones at once (disjoint faces, each its own params),
  // which together must separate the domain (a filter and a by-pass valve in parallel branches
  // do only together). Set-up calls: p holds no jump at the zones' faces afterwards, and on an
  // InputError the zones stay as they were.
  void set_porous_jump(std::span<const Index> faces, const PorousJumpParams& params);
  void set_porous_jumps(std::vector<PorousJumpZone> zones);
  // New parameters for the named zone from the next step on (a valve opening or closing,
  // valve.hpp); p keeps the jumps it holds. Throws InputError for an unknown zone or bad params.
  void set_porous_jump_params(std::string_view zone, const PorousJumpParams& params);
  // FluidParams::cell_velocity_from_fluxes, for a caller (the coupled system) whose sources
  // need cell velocities consistent with the face fluxes. Throws InputError as validate().
  void set_cell_velocity_from_fluxes(bool on);
  const PorousJump* porous_jump() const { return porous_jump_.get(); }

  // --- run ----------------------------------------------------------------------------------
  StepReport step(Real dt);  // one time step with params().algorithm
  // Steady SIMPLE until outer_tolerance or max_steady_iterations; `on_iteration` (optional) is
  // called after each iteration with its number (from 1), its report and whether it converged.
  using SteadyObserver =
      std::function<void(int iteration, const IterationReport& report, bool converged)>;
  StepReport solve_steady(const SteadyObserver& on_iteration = {});

  // --- results ------------------------------------------------------------------------------
  const VectorField& velocity() const { return state_.u; }
  const ScalarField& pressure() const { return state_.p; }
  const GradientField& pressure_gradient() const { return state_.grad_p; }
  std::span<const Real> face_mass_flux() const { return state_.flux; }
  Real time() const { return state_.time; }
  const FluidParams& params() const { return params_; }
  const mesh::Mesh& mesh() const { return *mesh_; }

  // --- state read by the monitor kernels (patch_forces.hpp, field_sampling.hpp) -------------
  // grad u_i per cell as the last momentum predictor (or initial condition) computed it.
  const std::array<GradientField, 3>& velocity_gradients() const { return state_.grad_u; }
  std::span<const Real> viscosity_field() const { return state_.viscosity; }  // mu per cell
  const BoundaryFaceData& boundary_data() const { return state_.boundary; }
  const BoundaryConditions& boundary_conditions() const { return bcs_; }
  const FvGeometry& geometry() const { return geom_; }
  // The velocity reconstruction (order >= 2 only) and the pressure gradient operator (the MLS
  // face integral at order >= 2); nullptr until the first step, steady solve or initial
  // condition builds the operators.
  const MlsFaceReconstruction* velocity_reconstruction() const { return mls_u_.get(); }
  const GradientOperator* pressure_gradient_operator() const { return grad_p_op_.get(); }

  // --- checkpoint and restart ---------------------------------------------------------------
  // Everything the next step depends on besides the set-up: the state (fields, fluxes and the
  // old time levels, boundary values, time, step count), the pressure jumps p holds at a porous
  // jump zone and the reference residual of the divergence check. The operators and linear
  // solvers are rebuilt from the set-up, which gives the same numbers.
  const FluidState& state() const { return state_; }
  std::span<const Real> porous_jump_values() const { return jump_; }
  Real divergence_reference() const { return first_residual_; }
  // The largest speed the boundary conditions have set in this run, and the initial (or
  // restored) field's: check_divergence stops a run whose cells exceed it by
  // divergence_speed_factor. A running maximum, as a flow outlives a drive that ramps down.
  Real velocity_scale_ = 0.0;
  bool initial_speed_counted_ = false;
  // With cell_velocity_from_fluxes, the pressure gradient the last rebuild of the cell
  // velocities left for the next momentum predictor (empty before it, and without the option).
  const GradientField& rebuilt_velocity_pressure_gradient() const { return momentum_grad_p_; }
  // Continues from what state(), porous_jump_values(), divergence_reference() and
  // rebuilt_velocity_pressure_gradient() gave for the same mesh, parameters and boundary
  // conditions. Throws InputError when a size differs.
  void restore(const FluidState& state, std::span<const Real> porous_jump_values,
               Real divergence_reference,
               std::span<const Vec3> rebuilt_velocity_pressure_gradient = {});

  // --- monitors -----------------------------------------------------------------------------
  Real flow_rate(std::string_view patch) const;      // volume flux out of the domain [m^3/s]
  Real mean_pressure(std::string_view patch) const;  // area-weighted face pressure [Pa]
  Real pressure_drop(std::string_view from_patch, std::string_view to_patch) const;
  // Area-weighted mean over the zone's faces of the pressure jump p(owner side) - p(neighbour
  // side) that the model puts there [Pa]: the porous jump's J on the faces it covers
  // (set_porous_jump), 0 elsewhere (an ideal filter is transparent to the fluid). Not the
  // difference of extrapolated cell pressures: next to a deposit the least-squares gradients
  // make that a discretisation artefact (docs/validation/coupling.md §6.1).
  Real pressure_drop_across_zone(std::string_view zone_name) const;
  // Volume flux through the zone's faces along their area vectors, owner -> neighbour [m^3/s]
  // (m^2/s in 2D). The generators' and Gmsh's filter zones have all their owners on the side
  // x < x_f, so this is the flow through the filter in +x.
  Real flow_rate_through_zone(std::string_view zone_name) const;

 private:
  // Stages (one file each).
  TimeDiscretisation begin_step(Real dt);
  void refresh_boundary(Real t);
  void update_velocity_gradients();
  void update_pressure_gradient();
  void ensure_operators();
  MomentumReport predict_momentum(const TimeDiscretisation& td, Real alpha_u);
  void correct(Real alpha_p, IterationReport& report);
  IterationReport simple_iteration(const TimeDiscretisation& td);
  StepReport simple_step(const TimeDiscretisation& td);
  StepReport piso_step(const TimeDiscretisation& td);
  void check_divergence(const IterationReport& it, long step, int outer);
  void fluxes_from_velocity();
  // The cell pressure gradient of the momentum equation: state_.grad_p, or with
  // cell_velocity_from_fluxes the one rebuild_velocity_from_fluxes left (once it has run).
  const GradientField& momentum_pressure_gradient() const;
  void rebuild_velocity_from_fluxes();

  const mesh::Mesh* mesh_;
  FluidParams params_;
  BoundaryConditions bcs_;
  FvGeometry geom_;
  FvPattern pattern_;
  FluidState state_;
  std::unique_ptr<GradientOperator> grad_u_op_, grad_p_op_;
  LeastSquaresGradient* grad_p_ls_ = nullptr;  // grad_p_op_ at order 1 (sink jump factors)
  bool sink_scaled_ = false;                   // its jump factors are set
  // Order >= 2: the velocity reconstruction (momentum_predictor.hpp), shared by the flux
  // correction (mls_flux_correction.hpp: same options and velocity Dirichlet mask).
  std::shared_ptr<const MlsFaceReconstruction> mls_u_;
  std::unique_ptr<MlsFluxCorrection> mls_flux_;
  std::unique_ptr<TetFaceMean> face_mean_;  // order 1 on tetrahedra (tet_face_mean.hpp)
  std::vector<Mat3> face_mean_hess_;        // its per-cell Hessian and gradient (work)
  std::vector<Vec3> face_mean_grad_;
  bool operators_dirty_ = true;
  bool total_pressure_ = false;  // some boundary face is a total-pressure inlet
  std::unique_ptr<linalg::LinearSolver> momentum_solver_, pressure_solver_;
  MomentumSystem momentum_;
  linalg::CsrMatrix momentum_work_, pressure_matrix_;
  VectorField h_rest_by_a_, hbya_;
  FaceFluxPrediction prediction_;
  GradientField momentum_grad_p_;  // cell_velocity_from_fluxes: (HbyA - u) a~_i / V per cell
  ScalarField p_prime_;
  GradientField grad_p_prime_;
  Real first_residual_ = 0.0;
  std::unique_ptr<PorousJump> porous_jump_;  // null: no zone
  std::vector<Real> jump_, jump_work_;       // the jumps the field p holds; work array
  // The jumps of p' at the zone that the corrected flux implies, J_lin(flux) - jump_ (in
  // jump_work_; state_.flux is the linearisation point).
  const std::vector<Real>& p_prime_jumps(std::span<const Real> flux);
};

}  // namespace frazil::fluid
