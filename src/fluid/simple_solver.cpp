// SIMPLE (Patankar & Spalding 1972) on the collocated grid, method.md §2.5:
//   1 momentum predictor  2 Rhie–Chow fluxes  3 p' solve  4 correct F, u, p  5 residuals.
// Transient SIMPLE repeats 1-5 within a time step until the residuals reach outer_tolerance.
//
// SIMPLEC (Van Doormaal & Raithby 1984; algorithm = "simplec"): the velocity correction keeps
// the neighbour corrections to first order, u'_P ~ sum_nb |a_nb| u'_P / a~, so
//   u'_P = -V / (a~ - sum_nb |a_nb|) grad p'_P,   F'_f = -rho V_f / (a~ - sum |a_nb|)_f ...
// (MomentumSystem::consistent_diag; the p' operator coefficient in rhie_chow.cpp) and the
// pressure takes the full correction (relax_pressure = 1 unless given). Only the correction
// changes: the predicted flux F* (rhie_chow.hpp) keeps D_f = V_f/a~_f, and p' -> 0 at
// convergence, so SIMPLE and SIMPLEC converge to the same discrete solution.
#include <string>

#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {

IterationReport FluidSolver::simple_iteration(const TimeDiscretisation& td) {
  IterationReport it;
  const MomentumReport mr = predict_momentum(td, params_.relax_velocity);  // 1
  it.momentum_residual = mr.residual;
  it.momentum_iterations = mr.iterations;
  it.linear_solvers_converged = mr.converged;
  const bool simplec = params_.algorithm == "simplec";
  correct(effective_relax_pressure(params_), it);  // 2-4
  if (simplec) {
    // correct() applied u' = -(V/a~_i) grad p'; SIMPLEC's is -(V/(a~_i - sum|a_nb|)) grad p'.
    const mesh::Mesh& m = *mesh_;
    for (int i = 0; i < m.dim(); ++i) {
      for (Index c = 0; c < m.n_cells(); ++c) {
        const Real v = m.cell_volume(c);
        const Real extra = v / momentum_.consistent_diag(i, c) - v / momentum_.diag(i, c);
        state_.u[i][c] -= extra * grad_p_prime_[c][i];
      }
    }
  }
  return it;
}

StepReport FluidSolver::simple_step(const TimeDiscretisation& td) {
  StepReport report;
  for (int outer = 1; outer <= params_.max_outer_iterations; ++outer) {
    report.iterations.push_back(simple_iteration(td));
    check_divergence(report.iterations.back(), state_.step_index + 1, outer);  // 5
    report.outer_iterations = outer;
    if (outer > 1 &&
        report.iterations.back().max_residual(mesh_->dim()) <= params_.outer_tolerance) {
      report.converged = true;
      break;
    }
  }
  return report;
}

StepReport FluidSolver::step(Real dt) {
  const TimeDiscretisation td = begin_step(dt);
  StepReport report = params_.algorithm == "piso" ? piso_step(td) : simple_step(td);
  state_.time += dt;
  state_.dt_old = dt;
  report.step = state_.step_index++;
  report.time = state_.time;
  report.dt = dt;
  return report;
}

StepReport FluidSolver::solve_steady(const SteadyObserver& on_iteration) {
  StepReport report;
  const TimeDiscretisation steady{};  // dt = 0: no time terms
  refresh_boundary(state_.time);
  first_residual_ = 0.0;
  for (int it = 1; it <= params_.max_steady_iterations; ++it) {
    report.iterations.push_back(simple_iteration(steady));
    check_divergence(report.iterations.back(), 0, it);
    report.outer_iterations = it;
    const bool converged =
        report.iterations.back().max_residual(mesh_->dim()) <= params_.outer_tolerance;
    if (on_iteration) on_iteration(it, report.iterations.back(), converged);
    if (converged) {
      report.converged = true;
      break;
    }
  }
  report.time = state_.time;
  return report;
}

}  // namespace frazil::fluid
