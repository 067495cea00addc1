#include "fluid/fluid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "fluid/balanced_form_weight.hpp"
#include "fluid/flux_velocity_reconstruction.hpp"
#include "fluid/mls_flux_correction.hpp"
#include "fluid/mls_gradient.hpp"
#include "fluid/pressure_corrector.hpp"
#include "fluid/sink_consistent_gradient.hpp"
#include "fluid/tet_face_mean.hpp"
#include "fluid/total_pressure_inlet.hpp"

namespace frazil::fluid {

FluidSolver::FluidSolver(const mesh::Mesh& mesh, FluidParams params, BoundaryConditions bcs)
    : mesh_(&mesh), params_(std::move(params)), bcs_(std::move(bcs)) {
  validate(params_);
  geom_ = build_fv_geometry(mesh);
  pattern_ = build_fv_pattern(mesh);
  momentum_solver_ = linalg::make_linear_solver(params_.momentum_solver);
  pressure_solver_ = linalg::make_linear_solver(params_.pressure_solver);
  const Index nc = mesh.n_cells();
  const auto n = static_cast<std::size_t>(nc);
  const auto nf = static_cast<std::size_t>(mesh.n_faces());
  state_.u = VectorField(nc);
  state_.u_prev_iter = state_.u_old = state_.u_old2 = state_.u;
  state_.p.assign(n, 0.0);
  state_.flux.assign(nf, 0.0);
  state_.flux_prev_iter = state_.flux_old = state_.flux_old2 = state_.flux;
  for (auto& g : state_.grad_u) g.assign(n, Vec3::Zero());
  state_.grad_p.assign(n, Vec3::Zero());
  state_.viscosity.assign(n, params_.viscosity);
  state_.inv_permeability.assign(n, 0.0);
  state_.forchheimer.assign(n, 0.0);
  state_.source_explicit = VectorField(nc);
  state_.source_implicit.assign(n, 0.0);
  refresh_boundary(0.0);
  fluxes_from_velocity();
}

FluidSolver::~FluidSolver() = default;

void FluidSolver::set_boundary_condition(std::string_view patch, PatchBc bc) {
  bcs_.set(patch, std::move(bc));
  operators_dirty_ = true;
  refresh_boundary(state_.time);
}

void FluidSolver::refresh_boundary(Real t) {
  state_.boundary = evaluate_boundary(*mesh_, bcs_, t);
  require_zero_net_flux_if_closed(*mesh_, state_.boundary, t);
  total_pressure_ = has_total_pressure_faces(state_.boundary);
  if (total_pressure_) apply_inlet_dynamic_pressure(state_, mesh_->n_boundary_faces());
  velocity_scale_ =
      std::max(velocity_scale_, boundary_velocity_scale(state_.boundary, params_.density));
}

void FluidSolver::ensure_operators() {
  if (!operators_dirty_) return;
  const auto& b = state_.boundary;
  std::vector<unsigned char> u_mask(b.velocity_kind.size()), p_mask(b.pressure_fixed);
  for (std::size_t k = 0; k < u_mask.size(); ++k) {
    u_mask[k] = b.velocity_kind[k] != FaceVelocityBc::zero_gradient ? 1 : 0;
  }
  auto grad_u_ls = std::make_unique<LeastSquaresGradient>(*mesh_, u_mask);
  face_mean_.reset();
  state_.face_mean_u.clear();
  state_.face_visc_u.clear();
  if (params_.order == 1 && mesh_->dim() == 3) {  // order-1 tetrahedra (tet_face_mean.hpp)
    face_mean_ = std::make_unique<TetFaceMean>(*mesh_, geom_, *grad_u_ls);
    if (face_mean_->empty()) face_mean_.reset();
  }
  grad_u_op_ = std::move(grad_u_ls);
  auto grad_p_ls = std::make_unique<LeastSquaresGradient>(*mesh_, p_mask);
  if (porous_jump_) porous_jump_->bind_gradient(*grad_p_ls);
  grad_p_ls_ = grad_p_ls.get();
  grad_p_op_ = std::move(grad_p_ls);
  if (params_.order >= 2) {  // MLS degree p: method.md §1.7-1.10, mls_gradient.hpp
    MlsReconstructionOptions mo;
    mo.degree = params_.order;
    if (params_.order == 2) {
      // The gradient of a quadratic fit caps the viscous term at O(h^2) (even degree: the
      // two-point face rule cancels only odd error terms), so p = 2 takes its Gauss-point
      // gradients from cubic fits on tie-complete stencils, with the jump term (eta = 4/3, from
      // cubic side values) that couples the wall cells (docs/validation/fluid.md, "Known
      // limits" of "MLS orders 2–3").
      mo.gradient_degree = 3;
      mo.complete_ties = true;
      mo.gradient_damping = 4.0 / 3.0;
    }
    if (params_.order == 3 && mesh_->dim() == 2) {
      // The same cap one degree up, at the boundary: the cubic fit's gradient is O(h^3) at the
      // one-sided wall and near-wall Gauss points (no symmetric cancellation there), an O(h^2)
      // momentum truncation error in the wall band that caps the pressure order; quartic
      // Gauss-point gradients lift it (docs/validation/fluid.md, "Known limits" of "MLS orders
      // 2–3"). 2D only: the 3D cell moments are exact to degree 3 (cell_central_moments).
      mo.gradient_degree = 4;
    }
    grad_p_ls_ = nullptr;
    grad_p_op_ = std::make_unique<MlsFaceIntegralGradient>(*mesh_, mo, p_mask);
    // One velocity reconstruction for the predictor and the flux correction (same options and
    // mask): it is the largest part of the 3D MLS memory (docs/performance/fluid.md, "MLS memory
    // in 3D").
    mls_u_ = std::make_shared<const MlsFaceReconstruction>(*mesh_, mo, velocity_dirichlet_mask(b));
    mls_flux_ = std::make_unique<MlsFluxCorrection>(mls_u_);
  }
  operators_dirty_ = false;
}

void FluidSolver::fluxes_from_velocity() {
  const mesh::Mesh& m = *mesh_;
  const Index ni = m.n_internal_faces();
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Vec3& s = m.face_area_vector(f);
    const Index P = m.owner(f);
    Vec3 uf = Vec3::Zero();
    if (f < ni) {
      const Real w = geom_.weight[f];
      uf = w * state_.u.at(P) + (1.0 - w) * state_.u.at(m.neighbour(f));
    } else {
      const auto fb = static_cast<std::size_t>(f - ni);
      switch (state_.boundary.velocity_kind[fb]) {
        case FaceVelocityBc::dirichlet:
          uf = state_.boundary.velocity[fb];
          break;
        case FaceVelocityBc::zero_gradient:
          uf = state_.u.at(P);
          break;
        case FaceVelocityBc::symmetry:
          uf = Vec3::Zero();
          break;
      }
    }
    state_.flux[f] = params_.density * uf.dot(s);
  }
  state_.flux_prev_iter = state_.flux;
}

void FluidSolver::set_initial_condition(const VectorField& u, const ScalarField& p) {
  const Index nc = mesh_->n_cells();
  if (u.size() != nc || static_cast<Index>(p.size()) != nc) {
    throw InputError("fluid initial condition: fields must have n_cells = " + std::to_string(nc) +
                     " entries");
  }
  state_.u = u;
  state_.p = p;
  state_.u_prev_iter = u;
  std::fill(jump_.begin(), jump_.end(), 0.0);  // p is taken to hold no jump at the zone
  fluxes_from_velocity();
  ensure_operators();
  update_pressure_gradient();
  update_velocity_gradients();
  if (total_pressure_) {  // p_b from the initial velocity
    update_inlet_dynamic_pressure(*mesh_, geom_, params_.density, state_);
    update_pressure_gradient();
  }
}

void FluidSolver::set_initial_condition(const VectorFunction& u, const ScalarFunction& p) {
  const Index nc = mesh_->n_cells();
  VectorField uc(nc);
  ScalarField pc(static_cast<std::size_t>(nc));
  for (Index c = 0; c < nc; ++c) {
    uc.set(c, u(mesh_->cell_centroid(c)));
    pc[c] = p(mesh_->cell_centroid(c));
  }
  set_initial_condition(uc, pc);
  for (Index f = 0; f < mesh_->n_internal_faces(); ++f) {
    state_.flux[f] = params_.density * u(mesh_->face_centroid(f)).dot(mesh_->face_area_vector(f));
  }
  state_.flux_prev_iter = state_.flux;
}

void FluidSolver::set_previous_level(const VectorFunction& u, Real dt_old) {
  if (!(dt_old > 0.0)) throw InputError("fluid previous level: dt_old must be > 0");
  const Index nc = mesh_->n_cells();
  for (Index c = 0; c < nc; ++c) state_.u_old.set(c, u(mesh_->cell_centroid(c)));
  for (Index f = 0; f < mesh_->n_faces(); ++f) {
    state_.flux_old[f] =
        params_.density * u(mesh_->face_centroid(f)).dot(mesh_->face_area_vector(f));
  }
  state_.history = 1;
  state_.dt_old = dt_old;
}

namespace {
void check_size(std::size_t got, Index want, const char* what) {
  if (static_cast<Index>(got) != want) {
    throw InputError(std::string("fluid ") + what + ": " + std::to_string(got) + " values for " +
                     std::to_string(want) + " cells");
  }
}
}  // namespace

void FluidSolver::set_viscosity_field(std::span<const Real> mu) {
  check_size(mu.size(), mesh_->n_cells(), "viscosity field");
  for (std::size_t c = 0; c < mu.size(); ++c) {
    if (!(mu[c] > 0.0) || !std::isfinite(mu[c])) {
      throw InputError("fluid viscosity field: mu = " + std::to_string(mu[c]) + " at cell " +
                       std::to_string(c) + " (must be finite and > 0)");
    }
  }
  state_.viscosity.assign(mu.begin(), mu.end());
}

void FluidSolver::set_porous_sink(std::span<const Real> inv_k, std::span<const Real> beta) {
  check_size(inv_k.size(), mesh_->n_cells(), "porous sink 1/K");
  check_size(beta.size(), mesh_->n_cells(), "porous sink Forchheimer coefficient");
  for (std::size_t c = 0; c < inv_k.size(); ++c) {
    if (!(inv_k[c] >= 0.0) || !(beta[c] >= 0.0)) {
      throw InputError("fluid porous sink: negative or NaN coefficient at cell " +
                       std::to_string(c));
    }
  }
  state_.inv_permeability.assign(inv_k.begin(), inv_k.end());
  state_.forchheimer.assign(beta.begin(), beta.end());
}

void FluidSolver::set_momentum_source(const VectorField& s_u, std::span<const Real> s_p) {
  check_size(static_cast<std::size_t>(s_u.size()), mesh_->n_cells(), "explicit momentum source");
  check_size(s_p.size(), mesh_->n_cells(), "implicit momentum source");
  for (std::size_t c = 0; c < s_p.size(); ++c) {
    if (!(s_p[c] >= 0.0)) {
      throw InputError("fluid momentum source: implicit coefficient " + std::to_string(s_p[c]) +
                       " < 0 at cell " + std::to_string(c) + " (would destabilise a_P)");
    }
  }
  state_.source_explicit = s_u;
  state_.source_implicit.assign(s_p.begin(), s_p.end());
}

void FluidSolver::set_porous_jump(std::span<const Index> faces, const PorousJumpParams& params) {
  if (params_.order != 1) {
    throw InputError("fluid.order = " + std::to_string(params_.order) +
                     ": the porous jump zone (filter medium resistance) supports order 1 only");
  }
  porous_jump_ =
      std::make_unique<PorousJump>(*mesh_, faces, params, params_.viscosity, params_.density);
  jump_.assign(porous_jump_->faces().size(), 0.0);  // the pressure field holds no jump yet
  operators_dirty_ = true;
  ensure_operators();
  update_pressure_gradient();
}

void FluidSolver::set_porous_jumps(std::vector<PorousJumpZone> zones) {
  if (params_.order != 1) {
    throw InputError("fluid.order = " + std::to_string(params_.order) +
                     ": the porous jump zones (filter media, valves) support order 1 only");
  }
  porous_jump_ =
      std::make_unique<PorousJump>(*mesh_, std::move(zones), params_.viscosity, params_.density);
  jump_.assign(porous_jump_->faces().size(), 0.0);  // the pressure field holds no jump yet
  operators_dirty_ = true;
  ensure_operators();
  update_pressure_gradient();
}

void FluidSolver::set_porous_jump_params(std::string_view zone, const PorousJumpParams& params) {
  const std::optional<std::size_t> k = porous_jump_ ? porous_jump_->find_zone(zone) : std::nullopt;
  if (!k) {
    throw InputError("fluid: no porous jump zone named '" + std::string(zone) + "'");
  }
  porous_jump_->set_params(*k, params);
}

void FluidSolver::restore(const FluidState& state, std::span<const Real> porous_jump_values,
                          Real divergence_reference,
                          std::span<const Vec3> rebuilt_velocity_pressure_gradient) {
  const std::size_t nc = static_cast<std::size_t>(mesh_->n_cells());
  const std::size_t nf = static_cast<std::size_t>(mesh_->n_faces());
  const std::size_t nb = static_cast<std::size_t>(mesh_->n_boundary_faces());
  const auto same = [](const VectorField& u, std::size_t n) {
    return u[0].size() == n && u[1].size() == n && u[2].size() == n;
  };
  const bool cells = same(state.u, nc) && same(state.u_prev_iter, nc) && same(state.u_old, nc) &&
                     same(state.u_old2, nc) && state.p.size() == nc && state.grad_p.size() == nc &&
                     state.grad_u[0].size() == nc && state.grad_u[1].size() == nc &&
                     state.grad_u[2].size() == nc && state.viscosity.size() == nc;
  const bool faces = state.flux.size() == nf && state.flux_prev_iter.size() == nf &&
                     state.flux_old.size() == nf && state.flux_old2.size() == nf &&
                     state.boundary.velocity.size() == nb && state.boundary.pressure.size() == nb;
  const bool gradient =
      rebuilt_velocity_pressure_gradient.empty() || rebuilt_velocity_pressure_gradient.size() == nc;
  if (!cells || !faces || !gradient || porous_jump_values.size() != jump_.size()) {
    throw InputError("fluid restore: the state's sizes do not match this mesh (" +
                     std::to_string(nc) + " cells, " + std::to_string(nf) + " faces, " +
                     std::to_string(jump_.size()) + " porous jump faces)");
  }
  state_ = state;
  jump_.assign(porous_jump_values.begin(), porous_jump_values.end());
  first_residual_ = divergence_reference;
  momentum_grad_p_.assign(rebuilt_velocity_pressure_gradient.begin(),
                          rebuilt_velocity_pressure_gradient.end());
  ensure_operators();
}

void FluidSolver::update_velocity_gradients() {
  const mesh::Mesh& m = *mesh_;
  const Index ni = m.n_internal_faces();
  const auto& b = state_.boundary;
  std::vector<Real> bv(static_cast<std::size_t>(m.n_boundary_faces()));
  // Not with a porous sink (u has kinks at its interfaces; the Hermite term is off there too,
  // momentum_predictor.cpp).
  auto zero = [](const ScalarField& v) {
    return std::all_of(v.begin(), v.end(), [](Real x) { return x == 0.0; });
  };
  const bool sink_free = zero(state_.inv_permeability) && zero(state_.forchheimer);
  if (!face_mean_ || !sink_free) {
    state_.face_mean_u.clear();
    state_.face_visc_u.clear();
  }
  for (int i = 0; i < m.dim(); ++i) {
    for (Index f = ni; f < m.n_faces(); ++f) {
      const auto fb = static_cast<std::size_t>(f - ni);
      if (b.velocity_kind[fb] == FaceVelocityBc::symmetry) {
        const Vec3 n = m.face_area_vector(f).normalized();
        const Vec3 up = state_.u.at(m.owner(f));
        bv[fb] = up[i] - up.dot(n) * n[i];
      } else {
        bv[fb] = b.velocity[fb][i];
      }
    }
    grad_u_op_->apply(state_.u[i], bv, state_.grad_u[i]);
    if (face_mean_ && sink_free) {
      if (i == 0) {
        state_.face_mean_u.assign(static_cast<std::size_t>(ni), Vec3::Zero());
        state_.face_visc_u.assign(static_cast<std::size_t>(ni), Vec3::Zero());
      }
      face_mean_grad_.resize(static_cast<std::size_t>(m.n_cells()));
      face_mean_hess_.resize(static_cast<std::size_t>(m.n_cells()));
      face_mean_->fit(state_.u[i], bv, face_mean_grad_, face_mean_hess_);
      face_mean_->add_face_terms(i, state_.grad_u[i], face_mean_grad_, face_mean_hess_,
                                 state_.face_mean_u);
      face_mean_->add_viscous_terms(i, state_.grad_u[i], face_mean_grad_, face_mean_hess_,
                                    params_.viscous_transpose, state_.face_visc_u);
    }
  }
}

const std::vector<Real>& FluidSolver::p_prime_jumps(std::span<const Real> flux) {
  // The corrected flux makes p + p' jump by J_lin(F) at the zone, so p' jumps by J_lin - jump_
  // and grad p + grad p' sees J_lin.
  porous_jump_->linearised_jumps(state_.flux, flux, jump_work_);
  for (std::size_t k = 0; k < jump_work_.size(); ++k) jump_work_[k] -= jump_[k];
  return jump_work_;
}

void FluidSolver::update_pressure_gradient() {
  grad_p_op_->apply(state_.p, state_.boundary.pressure, state_.grad_p);
  // The stencil entries across the zone carry p -+ J, J the jump the field p holds (jump_,
  // relaxed with p in correct(); porous_jump.hpp).
  if (porous_jump_) porous_jump_->add_to_gradient(jump_, state_.grad_p);
}

TimeDiscretisation FluidSolver::begin_step(Real dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw InputError("fluid step: dt = " + std::to_string(dt) + " must be finite and > 0");
  }
  if (state_.history >= 1) {
    state_.u_old2 = state_.u_old;
    state_.flux_old2 = state_.flux_old;
  }
  state_.u_old = state_.u;
  state_.flux_old = state_.flux;
  state_.history = std::min(state_.history + 1, 2);
  TimeDiscretisation td;
  td.dt = dt;
  if (params_.time_scheme == "bdf2" && state_.history == 2 && state_.dt_old > 0.0) {
    const Real w = dt / state_.dt_old;  // variable-step BDF2
    td.beta0 = (1.0 + 2.0 * w) / (1.0 + w);
    td.beta1 = 1.0 + w;
    td.beta2 = -w * w / (1.0 + w);
  }
  if (!initial_speed_counted_) {
    for (Index c = 0; c < mesh_->n_cells(); ++c) {
      Real speed2 = 0;
      for (int d = 0; d < mesh_->dim(); ++d) speed2 += state_.u[d][c] * state_.u[d][c];
      velocity_scale_ = std::max(velocity_scale_, std::sqrt(speed2));
    }
    initial_speed_counted_ = true;
  }
  refresh_boundary(state_.time + dt);
  // Fixed boundary fluxes follow the boundary values of the new time level.
  const Index ni = mesh_->n_internal_faces();
  for (Index f = ni; f < mesh_->n_faces(); ++f) {
    const auto fb = static_cast<std::size_t>(f - ni);
    if (state_.boundary.velocity_kind[fb] == FaceVelocityBc::dirichlet) {
      state_.flux[f] =
          params_.density * state_.boundary.velocity[fb].dot(mesh_->face_area_vector(f));
    }
  }
  return td;
}

MomentumReport FluidSolver::predict_momentum(const TimeDiscretisation& td, Real alpha_u) {
  ensure_operators();
  update_velocity_gradients();
  state_.u_prev_iter = state_.u;
  state_.flux_prev_iter = state_.flux;
  MomentumInputs in{*mesh_, geom_, pattern_, params_, state_, td, alpha_u};
  in.mls = mls_u_.get();  // order >= 2
  in.bcs = &bcs_;
  in.boundary_time = state_.time + td.dt;
  assemble_momentum(in, momentum_);
  if (grad_p_ls_ != nullptr) {
    // Porous-sink jumps: the fit of grad p and grad p' with the jump factors of this system
    // (sink_consistent_gradient.hpp); unchanged (theta empty) without a jump.
    std::vector<Real> theta =
        sink_consistent_scale(*grad_p_ls_, momentum_.a_tilde, momentum_.porous_sink);
    if (!theta.empty() || sink_scaled_) {
      sink_scaled_ = !theta.empty();
      grad_p_ls_->set_entry_scale(std::move(theta));
      update_pressure_gradient();
    }
  }
  return solve_momentum(*mesh_, momentum_, momentum_pressure_gradient(), state_.boundary.velocity,
                        *momentum_solver_, momentum_work_, state_.u);
}

void FluidSolver::set_cell_velocity_from_fluxes(bool on) {
  FluidParams p = params_;
  p.cell_velocity_from_fluxes = on;
  validate(p);
  params_ = std::move(p);
  momentum_grad_p_.clear();
}

const GradientField& FluidSolver::momentum_pressure_gradient() const {
  const bool own = params_.cell_velocity_from_fluxes && !momentum_grad_p_.empty();
  return own ? momentum_grad_p_ : state_.grad_p;
}

// Cell velocities from the corrected face fluxes (method.md §2.3), and the gradient G that
// makes the momentum equation hold for them, u = HbyA - (V/a~_i) G, for the next predictor and
// Rhie–Chow prediction. Two rebuilds, blended per cell by balanced_form_weight:
//  - full flux, u_full = fit of F (linear variation with this outer iteration's grad u taken
//    out: on tetrahedra the plain fit loses O(h grad u), which a~/V ~ rho/dt would turn into a
//    spurious G). Beside a deposit the cells carry the flow rate the faces carry (no jets).
//  - balanced, u_bal = HbyA + fit of (F - F^H), F^H the flux of HbyA: only the pressure part
//    of the fluxes is rebuilt, so the fit's error on HbyA does not enter G. In clear fluid on
//    tetrahedra the full-flux fit's O(h^2) error, times a~/V, set a pressure several times the
//    fluid solver's (docs/validation/coupling.md §7.4).
void FluidSolver::rebuild_velocity_from_fluxes() {
  const mesh::Mesh& m = *mesh_;
  const Index nc = m.n_cells();
  const std::vector<Real> weight = balanced_form_weight(m, momentum_, state_.source_implicit);
  reconstruct_velocity_from_fluxes(m, params_.density, state_.flux, state_.grad_u, state_.u);
  if (std::any_of(weight.begin(), weight.end(), [](Real w) { return w > 0.0; })) {
    std::vector<Real> pressure_flux(state_.flux.size());
    for (std::size_t f = 0; f < pressure_flux.size(); ++f)
      pressure_flux[f] = state_.flux[f] - prediction_.flux_without_pressure[f];
    VectorField u_pressure(nc);
    reconstruct_velocity_from_fluxes(m, params_.density, pressure_flux, u_pressure);
    for (int i = 0; i < m.dim(); ++i) {
      for (Index c = 0; c < nc; ++c) {
        const Real w = weight[static_cast<std::size_t>(c)];
        if (w == 0.0) continue;
        state_.u[i][c] = (1.0 - w) * state_.u[i][c] + w * (hbya_[i][c] + u_pressure[i][c]);
      }
    }
  }
  momentum_grad_p_.assign(static_cast<std::size_t>(nc), Vec3::Zero());
  for (int i = 0; i < m.dim(); ++i) {
    for (Index c = 0; c < nc; ++c) {
      momentum_grad_p_[c][i] =
          (hbya_[i][c] - state_.u[i][c]) * momentum_.diag(i, c) / m.cell_volume(c);
    }
  }
}

void FluidSolver::correct(Real alpha_p, IterationReport& report) {
  const mesh::Mesh& m = *mesh_;
  if (total_pressure_) {
    // Total-pressure inlets: p_b = p0 - 1/2 rho |u_b|^2 from the current velocity, and grad p
    // with it, so that the flux prediction and the velocity correction see one pressure field.
    update_inlet_dynamic_pressure(m, geom_, params_.density, state_);
    update_pressure_gradient();
  }
  compute_hbya(m, momentum_, state_.u, h_rest_by_a_, hbya_);
  if (!mls_flux_) {
    prediction_.want_flux_without_pressure = params_.cell_velocity_from_fluxes;
    predict_face_fluxes(m, geom_, params_.density, momentum_, state_, h_rest_by_a_, prediction_, {},
                        &momentum_pressure_gradient());
  } else {
    // Order >= 2: high-order Rhie–Chow pressure term (method.md §1.11, rhie_chow.hpp), the jump
    // of the pressure reconstructions, and the Gauss-point quadrature of the velocity
    // (mls_flux_correction.hpp).
    const auto* mls_p = dynamic_cast<const MlsFaceIntegralGradient*>(grad_p_op_.get());
    if (mls_p == nullptr) throw RunError("fluid: order >= 2 needs the MLS pressure gradient");
    std::vector<Real> jump(static_cast<std::size_t>(m.n_internal_faces()));
    mls_p->face_jumps(state_.p, state_.boundary.pressure, jump);
    predict_face_fluxes(m, geom_, params_.density, momentum_, state_, h_rest_by_a_, prediction_,
                        jump);
    mls_flux_->apply(m, geom_, params_.density, momentum_, state_.u, state_.boundary, &bcs_,
                     state_.time + momentum_.time.dt, prediction_.flux);
  }
  if (porous_jump_) porous_jump_->apply_to_prediction(geom_, state_.flux, prediction_);
  const int non_orth = effective_non_orthogonal_correctors(params_, geom_.max_non_orthogonality);
  PressureInputs in{
      m, geom_, pattern_, state_.boundary, *grad_p_op_, bcs_.pressure_is_floating(), non_orth};
  if (porous_jump_) {
    // The stencil entries of grad p' across the zone carry the p' jump that the flux implies
    // (the non-orthogonal T_f term needs it too: without it the plug flow through a Darcy jump
    // on split triangles diverges, docs/validation/fluid.md, "Porous jump face zone").
    in.complete_gradient = [this](std::span<const Real> flux, std::span<Vec3> grad) {
      porous_jump_->add_to_gradient(p_prime_jumps(flux), grad);
    };
  }
  const PressureReport pr = correct_pressure(in, prediction_, *pressure_solver_, pressure_matrix_,
                                             p_prime_, grad_p_prime_);
  report.continuity = std::max(report.continuity, pr.continuity);
  report.mass_imbalance = pr.mass_imbalance;
  report.pressure_iterations += pr.iterations;
  report.linear_solvers_converged = report.linear_solvers_converged && pr.converged;
  if (porous_jump_) {  // p + alpha_p p' holds jump_ + alpha_p (J_lin - jump_)
    const std::vector<Real>& dj = p_prime_jumps(prediction_.flux);
    for (std::size_t k = 0; k < dj.size(); ++k) jump_[k] += alpha_p * dj[k];
  }
  state_.flux = prediction_.flux;
  // u = HbyA - (V/a~_i) grad(p + p'); p += alpha_p p'.
  for (int i = 0; i < m.dim(); ++i) {
    for (Index c = 0; c < m.n_cells(); ++c) {
      state_.u[i][c] = hbya_[i][c] - m.cell_volume(c) / momentum_.diag(i, c) *
                                         (state_.grad_p[c][i] + grad_p_prime_[c][i]);
    }
  }
  if (params_.cell_velocity_from_fluxes) rebuild_velocity_from_fluxes();
  for (Index c = 0; c < m.n_cells(); ++c) state_.p[c] += alpha_p * p_prime_[c];
  update_pressure_gradient();
}

void FluidSolver::check_divergence(const IterationReport& it, long step, int outer) {
  const int dim = mesh_->dim();
  const Real r = it.max_residual(dim);
  auto fail = [&](const std::string& why) {
    // step: 1 for the first time step; 0 in a steady solve, whose iterations are counted alone.
    const std::string where = step > 0 ? fmt::format("step {}, outer iteration {}", step, outer)
                                       : fmt::format("iteration {}", outer);
    throw RunError(
        fmt::format("fluid: diverged at {} ({}; momentum residual {:.4g}, continuity "
                    "{:.4g})",
                    where, why, it.momentum_residual[0], it.continuity));
  };
  if (!std::isfinite(r)) fail("non-finite residual");
  // Growth is measured from the first residual above the outer tolerance: a fluid at rest has
  // zero residuals until something drives it, and that start is not a divergence.
  if (first_residual_ <= 0.0 && r > params_.outer_tolerance) first_residual_ = r;
  if (first_residual_ > 0.0 && r > params_.divergence_factor * first_residual_) {
    fail(fmt::format("residual {:.4g} is more than {:g} times its first value {:.4g}", r,
                     params_.divergence_factor, first_residual_));
  }
  // The first non-finite value, named by its field and cell; else the fastest cell against the
  // boundary conditions' speed.
  static constexpr const char* kVelocity[] = {"ux", "uy", "uz"};
  Real fastest = 0;
  Index fastest_cell = 0;
  for (Index c = 0; c < mesh_->n_cells(); ++c) {
    const char* field = nullptr;
    Real value = state_.p[c];
    if (!std::isfinite(value)) field = "pressure";
    for (int d = 0; d < dim && field == nullptr; ++d) {
      value = state_.u[d][c];
      if (!std::isfinite(value)) field = kVelocity[d];
    }
    if (field != nullptr) {
      const Vec3& x = mesh_->cell_centroid(c);
      fail(fmt::format("{} = {} at cell {}, centroid ({:.6g}, {:.6g}, {:.6g}) m", field, value, c,
                       x[0], x[1], x[2]));
    }
    Real speed2 = 0;
    for (int d = 0; d < dim; ++d) speed2 += state_.u[d][c] * state_.u[d][c];
    if (speed2 > fastest) {
      fastest = speed2;
      fastest_cell = c;
    }
  }
  fastest = std::sqrt(fastest);
  const Real scale = velocity_scale_;
  if (scale > 0 && fastest > params_.divergence_speed_factor * scale) {
    const Vec3& x = mesh_->cell_centroid(fastest_cell);
    fail(fmt::format(
        "speed {:.4g} m/s at cell {}, centroid ({:.6g}, {:.6g}, {:.6g}) m, is more "
        "than {:g} times the largest speed the boundary conditions or the initial field set, "
        "{:.4g} m/s",
        fastest, fastest_cell, x[0], x[1], x[2], params_.divergence_speed_factor, scale));
  }
}

}  // namespace frazil::fluid
