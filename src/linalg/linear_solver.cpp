#include "linalg/linear_solver.hpp"

#include <string>

#include "core/error.hpp"
#include "linalg/eigen_solvers.hpp"

namespace frazil::linalg {

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& s) {
  if (!(s.rel_tolerance > 0.0 && s.rel_tolerance < 1.0)) {
    throw InputError("linear solver: rel_tolerance = " + std::to_string(s.rel_tolerance) +
                     " outside (0, 1)");
  }
  if (s.abs_tolerance < 0.0) throw InputError("linear solver: abs_tolerance must be >= 0");
  if (s.max_iterations < 1) throw InputError("linear solver: max_iterations must be >= 1");
  if (s.method == "cg_ic") return std::make_unique<EigenCgIc>(s);
  if (s.method == "bicgstab_ilut") return std::make_unique<EigenBicgstabIlut>(s);
  throw InputError("linear solver: unknown method '" + s.method +
                   "' (valid: cg_ic, bicgstab_ilut)");
}

}  // namespace frazil::linalg
