#include "linalg/eigen_solvers.hpp"

#include <cmath>
#include <string>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include "core/error.hpp"

namespace frazil::linalg {
namespace {

using EigenCsr = Eigen::SparseMatrix<Real, Eigen::RowMajor, Index>;

EigenCsr to_eigen(const CsrMatrix& a) {
  const Eigen::Map<const EigenCsr> map(a.n_rows(), a.n_cols(), a.nnz(), a.row_offsets().data(),
                                       a.col_indices().data(), a.values().data());
  return EigenCsr(map);
}

void check_sizes(const CsrMatrix& a, std::span<const Real> b, std::span<Real> x) {
  if (a.n_rows() != a.n_cols() || static_cast<Index>(b.size()) != a.n_rows() ||
      static_cast<Index>(x.size()) != a.n_rows()) {
    throw RunError("linear solver: size mismatch (matrix " + std::to_string(a.n_rows()) + "x" +
                   std::to_string(a.n_cols()) + ", rhs " + std::to_string(b.size()) + ", x " +
                   std::to_string(x.size()) + ")");
  }
}

// Runs an Eigen iterative solver with the frazil tolerance convention.
template <class Solver>
SolveReport run(Solver& solver, const EigenCsr& m, const LinearSolverSettings& s,
                std::span<const Real> b, std::span<Real> x) {
  const Eigen::Map<const Eigen::VectorXd> bv(b.data(), static_cast<Eigen::Index>(b.size()));
  Eigen::Map<Eigen::VectorXd> xv(x.data(), static_cast<Eigen::Index>(x.size()));
  const Real bnorm = bv.norm();
  SolveReport report;
  if (bnorm == 0.0) {
    xv.setZero();
    report.converged = true;
    return report;
  }
  // Already converged (warm start at the solution): skip the factorisation.
  Eigen::VectorXd r = bv - m * xv;
  const Real target = std::max(s.rel_tolerance * bnorm, s.abs_tolerance);
  if (r.norm() <= target) {
    report.residual = r.norm() / bnorm;
    report.converged = true;
    return report;
  }
  solver.setTolerance(target / bnorm);
  solver.setMaxIterations(s.max_iterations);
  solver.compute(m);
  if (solver.info() == Eigen::NumericalIssue) {
    throw RunError("linear solver: preconditioner factorisation failed (numerical issue)");
  }
  Eigen::VectorXd guess = xv;
  xv = solver.solveWithGuess(bv, guess);
  r = bv - m * xv;
  report.iterations = static_cast<int>(solver.iterations());
  report.residual = r.norm() / bnorm;
  report.converged = std::isfinite(report.residual) && r.norm() <= 1.0001 * target;
  return report;
}

}  // namespace

SolveReport EigenCgIc::solve(const CsrMatrix& a, std::span<const Real> b, std::span<Real> x) {
  check_sizes(a, b, x);
  const EigenCsr m = to_eigen(a);
  Eigen::ConjugateGradient<EigenCsr, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<Real, Eigen::Lower, Eigen::AMDOrdering<Index>>>
      solver;
  return run(solver, m, settings_, b, x);
}

SolveReport EigenBicgstabIlut::solve(const CsrMatrix& a, std::span<const Real> b,
                                     std::span<Real> x) {
  check_sizes(a, b, x);
  const EigenCsr m = to_eigen(a);
  Eigen::BiCGSTAB<EigenCsr, Eigen::IncompleteLUT<Real, Index>> solver;
  solver.preconditioner().setDroptol(settings_.ilut_drop_tolerance);
  solver.preconditioner().setFillfactor(settings_.ilut_fill_factor);
  return run(solver, m, settings_, b, x);
}

}  // namespace frazil::linalg
