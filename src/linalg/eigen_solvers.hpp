#pragma once
// Eigen backends of LinearSolver (private to src/linalg: src/fluid never sees Eigen sparse types).
//
// EigenCgIc: Eigen::ConjugateGradient with IncompleteCholesky (AMD ordering), for SPD systems.
// EigenBicgstabIlut: Eigen::BiCGSTAB with IncompleteLUT, for general non-symmetric systems.
// The symbolic analysis (fill-reducing ordering) is kept while the sparsity pattern stays the
// same; the numerical factorisation is redone when the values change (and reused when a solve
// repeats the last matrix, as for the velocity components).

#include <memory>

#include "linalg/linear_solver.hpp"

namespace frazil::linalg {

class EigenCgIc final : public LinearSolver {
 public:
  explicit EigenCgIc(const LinearSolverSettings& s);
  ~EigenCgIc() override;
  SolveReport solve(const CsrMatrix& a, std::span<const Real> b, std::span<Real> x) override;
  std::string_view name() const override { return "cg_ic"; }

 private:
  struct Impl;
  LinearSolverSettings settings_;
  std::unique_ptr<Impl> impl_;
};

class EigenBicgstabIlut final : public LinearSolver {
 public:
  explicit EigenBicgstabIlut(const LinearSolverSettings& s);
  ~EigenBicgstabIlut() override;
  SolveReport solve(const CsrMatrix& a, std::span<const Real> b, std::span<Real> x) override;
  std::string_view name() const override { return "bicgstab_ilut"; }

 private:
  struct Impl;
  LinearSolverSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace frazil::linalg
