#include "particles/contact/solver.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "particles/contact/operators.hpp"

namespace frazil::particles::contact {

SolverKind solver_from_name(std::string_view name) {
  if (name == "uzawa") return SolverKind::uzawa;
  if (name == "apgd") return SolverKind::apgd;
  if (name == "pgs") return SolverKind::pgs;
  throw InputError("unknown contact solver '" + std::string(name) + "'; valid: uzawa, apgd, pgs");
}

std::string_view solver_name(SolverKind kind) {
  switch (kind) {
    case SolverKind::uzawa:
      return "uzawa";
    case SolverKind::apgd:
      return "apgd";
    case SolverKind::pgs:
      return "pgs";
  }
  return "?";
}

int default_max_iterations(SolverKind kind) {
  return kind == SolverKind::uzawa ? 10000 : 1000;
}

SolverResult solve(const ContactProblem& pb, const SolverOptions& opt, std::span<Real> lambda,
                   std::span<Vec3> v, std::span<Real> phi) {
  if (pb.n_rows() == 0) {
    std::copy(pb.v_hat.begin(), pb.v_hat.end(), v.begin());
    SolverResult r;
    r.converged = true;
    return r;
  }
  switch (opt.kind) {
    case SolverKind::uzawa:
      return solve_uzawa(pb, opt, lambda, v, phi);
    case SolverKind::apgd:
      return solve_apgd(pb, opt, lambda, v, phi);
    case SolverKind::pgs:
      return solve_pgs(pb, opt, lambda, v, phi);
  }
  return {};
}

Real estimate_lambda_max(const ContactProblem& pb, int iterations) {
  const auto n = static_cast<std::size_t>(pb.n_rows());
  if (n == 0) return 0;
  std::vector<Real> x(n), b(n), y(n);
  std::vector<Vec3> v(static_cast<std::size_t>(pb.n_particles()));
  constraint_values(pb, pb.v_hat, b);
  // Deterministic, non-degenerate start vector.
  for (std::size_t c = 0; c < n; ++c)
    x[c] = 1.0 + 0.25 * std::sin(1.0 + 0.7 * static_cast<Real>(c));
  Real nx = std::sqrt(dot(x, x));
  for (auto& e : x) e /= nx;
  Real est = 0;
  for (int k = 0; k < iterations; ++k) {
    product(pb, x, v, y);
    for (std::size_t c = 0; c < n; ++c) y[c] -= b[c];  // A x
    est = std::sqrt(dot(y, y));
    if (est == 0) return 0;
    for (std::size_t c = 0; c < n; ++c) x[c] = y[c] / est;
  }
  return est;
}

Real gershgorin_bound(const ContactProblem& pb) {
  const ContactRows& r = pb.rows;
  Real bound = 0;
  auto count = [&](Index p) { return static_cast<Real>(pb.adj_start[p + 1] - pb.adj_start[p]); };
  for (Index c = 0; c < r.size(); ++c) {
    Real s = count(r.i[c]) * pb.inv_mass[r.i[c]];
    if (r.j[c] != kInvalidIndex) s += count(r.j[c]) * pb.inv_mass[r.j[c]];
    bound = std::max(bound, s);
  }
  return pb.dt * pb.dt * bound;
}

}  // namespace frazil::particles::contact
