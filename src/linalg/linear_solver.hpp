#pragma once
// One interface for the sparse linear solves of the fluid solver (method.md §2.7).
//
//   cg_ic          conjugate gradients + incomplete Cholesky (SPD: pressure correction)
//   bicgstab_ilut  BiCGSTAB + incomplete LU with threshold (non-symmetric: momentum)
//
// Backends live behind make_linear_solver() so a PETSc (KSP/hypre) backend can be added without
// touching src/fluid. The convergence test is ||b - A x|| <= max(rel_tolerance ||b||,
// abs_tolerance); a solve that stops on the iteration cap reports converged = false and the
// caller decides (warn or fail) — nothing is clamped silently.

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "core/types.hpp"
#include "linalg/csr_matrix.hpp"

namespace frazil::linalg {

struct LinearSolverSettings {
  std::string method = "bicgstab_ilut";  // cg_ic | bicgstab_ilut
  Real rel_tolerance = 1e-8;             // relative to ||b||, (0, 1)
  Real abs_tolerance = 0.0;              // absolute floor on ||b - A x||, >= 0
  int max_iterations = 1000;             // >= 1
  Real ilut_drop_tolerance = 1e-5;       // ILUT: entries below this (relative) are dropped
  int ilut_fill_factor = 10;             // ILUT: fill per row relative to A
};

struct SolveReport {
  int iterations = 0;
  Real residual = 0.0;  // final ||b - A x|| / ||b|| (0 when b = 0)
  bool converged = false;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  // Solves A x = b starting from the given x (warm start). A must be square, sizes must match.
  virtual SolveReport solve(const CsrMatrix& a, std::span<const Real> b, std::span<Real> x) = 0;
  virtual std::string_view name() const = 0;
};

// Throws InputError for an unknown method (the message lists the valid ones) or bad settings.
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings);

}  // namespace frazil::linalg
