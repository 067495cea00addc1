// PISO (Issa 1986), method.md §2.5: one momentum predictor without relaxation, then
// piso_correctors pressure correctors, each re-evaluating H(u) with the corrected velocity
// (u = HbyA(u) - (V/a) grad p), pressure updated without relaxation. For CFL <~ 1.
#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {

StepReport FluidSolver::piso_step(const TimeDiscretisation& td) {
  StepReport report;
  IterationReport it;
  const MomentumReport mr = predict_momentum(td, 1.0);
  it.momentum_residual = mr.residual;
  it.momentum_iterations = mr.iterations;
  it.linear_solvers_converged = mr.converged;
  for (int k = 0; k < params_.piso_correctors; ++k) correct(1.0, it);
  report.iterations.push_back(it);
  check_divergence(it, state_.step_index + 1, 1);
  report.outer_iterations = 1;
  report.converged = true;
  return report;
}

}  // namespace frazil::fluid
