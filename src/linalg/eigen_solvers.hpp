#pragma once
// Eigen backends of LinearSolver (private to src/linalg: src/fluid never sees Eigen sparse types).
//
// EigenCgIc: Eigen::ConjugateGradient with IncompleteCholesky (AMD ordering), for SPD systems.
// EigenBicgstabIlut: Eigen::BiCGSTAB with IncompleteLUT, for general non-symmetric systems.
// The preconditioner is rebuilt at every solve (the matrix values change each outer iteration).

#include "linalg/linear_solver.hpp"

namespace frazil::linalg {

class EigenCgIc final : public LinearSolver {
 public:
  explicit EigenCgIc(const LinearSolverSettings& s) : settings_(s) {}
  SolveReport solve(const CsrMatrix& a, std::span<const Real> b, std::span<Real> x) override;
  std::string_view name() const override { return "cg_ic"; }

 private:
  LinearSolverSettings settings_;
};

class EigenBicgstabIlut final : public LinearSolver {
 public:
  explicit EigenBicgstabIlut(const LinearSolverSettings& s) : settings_(s) {}
  SolveReport solve(const CsrMatrix& a, std::span<const Real> b, std::span<Real> x) override;
  std::string_view name() const override { return "bicgstab_ilut"; }

 private:
  LinearSolverSettings settings_;
};

}  // namespace frazil::linalg
