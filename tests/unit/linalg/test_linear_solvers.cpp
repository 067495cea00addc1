// Linear solvers against known solutions: SPD 2D Laplacian (cg_ic) and a non-symmetric
// upwind convection-diffusion operator (bicgstab_ilut); x_exact chosen, b = A x_exact.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "linalg/linear_solver.hpp"

namespace frazil::linalg {
namespace {

// n x n grid, 5-point Laplacian with Dirichlet boundaries (SPD), plus optional upwind
// convection c in +x (makes it non-symmetric, still an M-matrix).
CsrMatrix grid_operator(int n, Real c) {
  TripletAssembler t(n * n, n * n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Index p = j * n + i;
      t.add(p, p, 4.0 + c);
      if (i > 0) t.add(p, p - 1, -1.0 - c);
      if (i < n - 1) t.add(p, p + 1, -1.0);
      if (j > 0) t.add(p, p - n, -1.0);
      if (j < n - 1) t.add(p, p + n, -1.0);
    }
  }
  return t.build();
}

Real max_error(const std::vector<Real>& a, const std::vector<Real>& b) {
  Real e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

struct Case {
  const char* method;
  Real convection;
};

class SolverTest : public ::testing::TestWithParam<Case> {};

TEST_P(SolverTest, RecoversKnownSolution) {
  const int n = 40;
  const CsrMatrix a = grid_operator(n, GetParam().convection);
  std::vector<Real> x_exact(static_cast<std::size_t>(n * n));
  for (std::size_t k = 0; k < x_exact.size(); ++k) x_exact[k] = std::sin(0.37 * k) + 0.5;
  std::vector<Real> b(x_exact.size());
  a.multiply(x_exact, b);
  LinearSolverSettings s;
  s.method = GetParam().method;
  s.rel_tolerance = 1e-12;
  const auto solver = make_linear_solver(s);
  EXPECT_EQ(solver->name(), GetParam().method);
  std::vector<Real> x(x_exact.size(), 0.0);
  const SolveReport r = solver->solve(a, b, x);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.iterations, 0);
  EXPECT_LE(r.residual, 1e-12);
  EXPECT_LT(max_error(x, x_exact), 1e-9);
  // Warm start at the solution: no iterations needed.
  const SolveReport again = solver->solve(a, b, x);
  EXPECT_EQ(again.iterations, 0);
  EXPECT_TRUE(again.converged);
}

INSTANTIATE_TEST_SUITE_P(Backends, SolverTest,
                         ::testing::Values(Case{"cg_ic", 0.0}, Case{"bicgstab_ilut", 0.0},
                                           Case{"bicgstab_ilut", 5.0}));

TEST(LinearSolver, IterationCapIsReportedNotHidden) {
  const CsrMatrix a = grid_operator(30, 0.0);
  std::vector<Real> b(900, 1.0), x(900, 0.0);
  LinearSolverSettings s;
  s.method = "cg_ic";
  s.rel_tolerance = 1e-14;
  s.max_iterations = 1;
  const SolveReport r = make_linear_solver(s)->solve(a, b, x);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_GT(r.residual, 1e-14);
}

TEST(LinearSolver, ZeroRhsGivesZero) {
  const CsrMatrix a = grid_operator(5, 0.0);
  std::vector<Real> b(25, 0.0), x(25, 3.0);
  const SolveReport r = make_linear_solver({})->solve(a, b, x);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(x[7], 0.0);
}

TEST(LinearSolver, BadSettingsAreInputErrors) {
  LinearSolverSettings s;
  s.method = "gmres_amg";
  EXPECT_THROW(make_linear_solver(s), InputError);
  s.method = "cg_ic";
  s.rel_tolerance = 0.0;
  EXPECT_THROW(make_linear_solver(s), InputError);
}

TEST(LinearSolver, SizeMismatchIsARunError) {
  const CsrMatrix a = grid_operator(3, 0.0);
  std::vector<Real> b(8, 1.0), x(9, 0.0);
  EXPECT_THROW(make_linear_solver({})->solve(a, b, x), RunError);
}

}  // namespace
}  // namespace frazil::linalg
