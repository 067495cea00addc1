#include "particles/contact/operators.hpp"

#include "particles/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace frazil::particles::contact {

void velocities(const ContactProblem& pb, std::span<const Real> lambda, std::span<Vec3> v) {
  const Index np = pb.n_particles();
  const Real dt = pb.dt;
#pragma omp parallel for schedule(static) if (np > kParallelMin)
  for (Index p = 0; p < np; ++p) {
    Vec3 f = Vec3::Zero();
    for (Index k = pb.adj_start[p]; k < pb.adj_start[p + 1]; ++k) {
      const Index c = pb.adj_row[k];
      f += (pb.adj_sign[k] * lambda[c]) * pb.rows.normal[c];
    }
    v[p] = pb.v_hat[p] + (dt * pb.inv_mass[p]) * f;
  }
}

void constraint_values(const ContactProblem& pb, std::span<const Vec3> v, std::span<Real> phi) {
  const ContactRows& r = pb.rows;
  const Index n = r.size();
  const Real dt = pb.dt;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (Index c = 0; c < n; ++c) {
    const Vec3 rel = r.j[c] != kInvalidIndex ? Vec3(v[r.j[c]] - v[r.i[c]]) : v[r.i[c]];
    phi[c] = r.target_gap[c] + dt * rel.dot(r.normal[c]);
  }
}

void product(const ContactProblem& pb, std::span<const Real> lambda, std::span<Vec3> v,
             std::span<Real> phi) {
  velocities(pb, lambda, v);
  constraint_values(pb, v, phi);
}

Real objective(std::span<const Real> lambda, std::span<const Real> phi, std::span<const Real> b,
               Real* scale) {
  Real s = 0, a = 0;
  const auto n = static_cast<std::ptrdiff_t>(lambda.size());
#pragma omp parallel for reduction(+ : s, a) schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t c = 0; c < n; ++c) {
    const Real t = lambda[c] * (phi[c] + b[c]);
    s += t;
    a += std::abs(t);
  }
  if (scale != nullptr) *scale = 0.5 * a;
  return 0.5 * s;
}

StopMeasure stop_measure(std::span<const Real> lambda, std::span<const Real> phi) {
  Real viol = 0, act = 0;
  const auto n = static_cast<std::ptrdiff_t>(lambda.size());
#pragma omp parallel for reduction(max : viol, act) schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t c = 0; c < n; ++c) {
    viol = std::max(viol, -phi[c]);
    if (lambda[c] > 0) act = std::max(act, phi[c]);
  }
  return {viol, act};
}

void record_stop(SolverResult& result, int iterations, const StopMeasure& m, Real tolerance) {
  result.iterations = iterations;
  result.violation = m.violation;
  result.active_gap = m.active_gap;
  result.converged = m.converged(tolerance);
}

Real dot(std::span<const Real> a, std::span<const Real> b) {
  Real s = 0;
  const auto n = static_cast<std::ptrdiff_t>(a.size());
#pragma omp parallel for reduction(+ : s) schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t c = 0; c < n; ++c) s += a[c] * b[c];
  return s;
}

}  // namespace frazil::particles::contact
