#pragma once
// Physical-bound stop of a coupled run (issue #8): a run whose fields stay finite but whose
// solvers no longer converge must stop with a clear error instead of crawling.
//
// A coupled step "stalls" when
//   - fluid: SIMPLE ends at its outer-iteration cap (max_outer_iterations) without meeting
//     outer_tolerance AND its largest normalised residual (momentum or continuity,
//     fluid::IterationReport::max_residual) is above residual_factor x outer_tolerance, or
//   - contacts: the contact solver ends a (sub-)step at its iteration cap without converging.
// `steps` consecutive stalled steps of one kind stop the run: check() throws frazil::RunError
// naming the quantity, its value and the limit. 0 steps: never stop.
//
// Why a residual factor and not the cap alone (docs/validation/coupling.md §7.1): the consistent
// mode's demo ends SIMPLE at its 20-iteration cap in 758 consecutive late steps, but its largest
// residual there stays below 2 x outer_tolerance (it converges slowly); the runaway paper mode sits
// at the cap with continuity residuals 1e-3 to 1e-1 (10^2 to 10^4 x outer_tolerance).

#include <string>

#include "core/types.hpp"
#include "coupling/coupled_step.hpp"

namespace frazil::coupling {

struct StallLimits {
  int steps = 50;                // consecutive stalled steps that stop the run; 0: never
  Real residual_factor = 10;     // fluid stall: residual > residual_factor x outer_tolerance
  int max_outer_iterations = 0;  // the fluid's cap (FluidParams::max_outer_iterations)
  Real outer_tolerance = 0;      // FluidParams::outer_tolerance
  void validate() const;         // InputError naming the field
};

class StallMonitor {
 public:
  explicit StallMonitor(const StallLimits& limits);
  // Counts the step; throws RunError on the limits.steps-th consecutive stalled step.
  void check(const CoupledStepReport& step);
  int fluid_stalled() const { return fluid_run_; }      // current consecutive count
  int contact_stalled() const { return contact_run_; }  // current consecutive count

 private:
  StallLimits limits_;
  int fluid_run_ = 0, contact_run_ = 0;
  Real fluid_first_time_ = 0, contact_first_time_ = 0;
};

}  // namespace frazil::coupling
