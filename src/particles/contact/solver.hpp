#pragma once
// Contact solvers for the dual problem min_{lambda >= 0} 1/2 lambda^T A lambda + b^T lambda
// (method.md §3.4-3.7), selected by name (case-file values `uzawa`, `apgd`, `pgs`):
//   uzawa  projected gradient, rho = 1.8/lambda_max(A) (power iterations; halved when q
//          increases) or rho_safe (Gershgorin bound)                     [paper eq. 14, fixed]
//   apgd   Nesterov accelerated projected gradient with backtracking and adaptive restart,
//          best iterate kept (Mazhar et al. 2015; Project Chrono ChSolverAPGD)     [§3.6]
//   pgs    projected Gauss-Seidel, symmetric sweeps (forward + backward)          [§3.5]
// All start from `lambda` (warm start), stop on the common test of operators.hpp or at the
// iteration cap, and report iterations and residual in SolverResult (never silent).

#include <span>
#include <string_view>

#include "particles/contact/contact_problem.hpp"

namespace frazil::particles::contact {

enum class SolverKind { uzawa, apgd, pgs };
SolverKind solver_from_name(std::string_view name);  // InputError listing valid names
std::string_view solver_name(SolverKind kind);

enum class UzawaStep { power, gershgorin };

struct SolverOptions {
  SolverKind kind = SolverKind::apgd;
  Real tolerance = 0;      // m, absolute (the system sets 1e-3 r_min)
  int max_iterations = 0;  // 0: default, 1e4 for uzawa, 1e3 for apgd and pgs
  UzawaStep uzawa_step = UzawaStep::power;
  Real uzawa_factor = 1.8;  // rho = factor / lambda_max
  int power_iterations = 20;
  Real pgs_relaxation = 1.0;  // omega_s in (0, 2)
};

struct SolverResult {
  int iterations = 0;
  int products = 0;  // products with A (or full sweeps for PGS)
  Real violation = 0;
  Real active_gap = 0;
  bool converged = false;
  Real residual() const { return violation > active_gap ? violation : active_gap; }
};

int default_max_iterations(SolverKind kind);

// lambda: in warm start, out solution; v: out end-of-step velocities; phi: out constraint
// values at v. Sizes: rows, particles, rows.
SolverResult solve(const ContactProblem& pb, const SolverOptions& opt, std::span<Real> lambda,
                   std::span<Vec3> v, std::span<Real> phi);
SolverResult solve_uzawa(const ContactProblem& pb, const SolverOptions& opt, std::span<Real> lambda,
                         std::span<Vec3> v, std::span<Real> phi);
SolverResult solve_apgd(const ContactProblem& pb, const SolverOptions& opt, std::span<Real> lambda,
                        std::span<Vec3> v, std::span<Real> phi);
SolverResult solve_pgs(const ContactProblem& pb, const SolverOptions& opt, std::span<Real> lambda,
                       std::span<Vec3> v, std::span<Real> phi);

// Estimates lambda_max(A) by power iterations (matrix-free).
Real estimate_lambda_max(const ContactProblem& pb, int iterations);
// Gershgorin bound dt^2 max_c (n_i/m_i + n_j/m_j).
Real gershgorin_bound(const ContactProblem& pb);

}  // namespace frazil::particles::contact
