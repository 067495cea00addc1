// SIMPLE (Patankar & Spalding 1972) on the collocated grid, method.md §2.5:
//   1 momentum predictor  2 Rhie–Chow fluxes  3 p' solve  4 correct F, u, p  5 residuals.
// Transient SIMPLE repeats 1-5 within a time step until the residuals reach outer_tolerance.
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
  correct(params_.relax_pressure, it);  // 2-4
  return it;
}

StepReport FluidSolver::simple_step(const TimeDiscretisation& td) {
  StepReport report;
  for (int outer = 1; outer <= params_.max_outer_iterations; ++outer) {
    report.iterations.push_back(simple_iteration(td));
    check_divergence(report.iterations.back(), state_.step_index, outer);  // 5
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

StepReport FluidSolver::solve_steady() {
  StepReport report;
  const TimeDiscretisation steady{};  // dt = 0: no time terms
  refresh_boundary(state_.time);
  first_residual_ = 0.0;
  for (int it = 1; it <= params_.max_steady_iterations; ++it) {
    report.iterations.push_back(simple_iteration(steady));
    check_divergence(report.iterations.back(), 0, it);
    report.outer_iterations = it;
    if (report.iterations.back().max_residual(mesh_->dim()) <= params_.outer_tolerance) {
      report.converged = true;
      break;
    }
  }
  report.time = state_.time;
  return report;
}

}  // namespace frazil::fluid
