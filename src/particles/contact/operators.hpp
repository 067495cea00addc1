#pragma once
// Matrix-free kernels of the projection problem (method.md §3.4), pure functions:
//   v(lambda) = v^ + dt M~^-1 G^T lambda           (scatter as a per-particle gather)
//   phi(v)    = D' + dt G v                        (= A lambda + b = grad q)
//   q(lambda) = 1/2 lambda^T A lambda + b^T lambda = 1/2 lambda.(phi(lambda) + b), b = phi(v^)
// and the common stopping test:
//   max_c max(0, -phi_c) <= tol   and   max_{c: lambda_c > 0} phi_c <= tol.

#include <span>

#include "particles/contact/contact_problem.hpp"
#include "particles/contact/solver.hpp"

namespace frazil::particles::contact {

void velocities(const ContactProblem& pb, std::span<const Real> lambda, std::span<Vec3> v);
void constraint_values(const ContactProblem& pb, std::span<const Vec3> v, std::span<Real> phi);
// phi = phi(v(lambda)) (one "product with A"), using v as scratch.
void product(const ContactProblem& pb, std::span<const Real> lambda, std::span<Vec3> v,
             std::span<Real> phi);
// `scale` (optional) receives 1/2 sum |lambda (phi + b)|, the size of the rounding error's
// reference for comparisons of q between iterates.
Real objective(std::span<const Real> lambda, std::span<const Real> phi, std::span<const Real> b,
               Real* scale = nullptr);

struct StopMeasure {
  Real violation = 0;   // max(0, -phi) over all rows, m
  Real active_gap = 0;  // max phi over rows with lambda > 0, m
  Real residual() const { return violation > active_gap ? violation : active_gap; }
  bool converged(Real tol) const { return violation <= tol && active_gap <= tol; }
};
StopMeasure stop_measure(std::span<const Real> lambda, std::span<const Real> phi);
// Puts the iteration count and the final stopping measure into a solver's result.
void record_stop(SolverResult& result, int iterations, const StopMeasure& m, Real tolerance);

Real dot(std::span<const Real> a, std::span<const Real> b);

}  // namespace frazil::particles::contact
