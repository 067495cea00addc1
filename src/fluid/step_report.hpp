#pragma once
// What one outer iteration and one time step (or steady solve) report (method.md §2.5).

#include <array>
#include <vector>

#include "core/types.hpp"

namespace frazil::fluid {

struct IterationReport {
  std::array<Real, 3> momentum_residual{0.0, 0.0, 0.0};  // normalised initial residuals
  Real continuity = 0.0;      // mass imbalance of the predicted fluxes F* (normalised)
  Real mass_imbalance = 0.0;  // mass imbalance after the pressure correction (normalised)
  int momentum_iterations = 0;
  int pressure_iterations = 0;
  bool linear_solvers_converged = true;
  Real max_residual(int dim) const {
    Real r = continuity;
    for (int i = 0; i < dim; ++i) r = r > momentum_residual[i] ? r : momentum_residual[i];
    return r;
  }
};

struct StepReport {
  long step = 0;    // index of the step (0-based); steady solves report 0
  Real time = 0.0;  // time at the end of the step
  Real dt = 0.0;    // 0 for a steady solve
  int outer_iterations = 0;
  bool converged = false;  // residuals reached outer_tolerance (PISO: always true)
  std::vector<IterationReport> iterations;
  const IterationReport& last() const { return iterations.back(); }
};

}  // namespace frazil::fluid
