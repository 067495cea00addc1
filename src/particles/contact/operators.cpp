#include "particles/contact/operators.hpp"

#include "particles/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace frazil::particles::contact {

void velocities(const ContactProblem& pb, std::span<const Real> lambda, std::span<Vec3> v) {
  const Real dt = pb.dt;
  parallel_for(pb.n_particles(), [&](std::ptrdiff_t p) {
    Vec3 f = Vec3::Zero();
    for (Index k = pb.adj_start[p]; k < pb.adj_start[p + 1]; ++k) {
      const Index c = pb.adj_row[k];
      f += (pb.adj_sign[k] * lambda[c]) * pb.rows.normal[c];
    }
    v[p] = pb.v_hat[p] + (dt * pb.inv_mass[p]) * f;
  });
}

void constraint_values(const ContactProblem& pb, std::span<const Vec3> v, std::span<Real> phi) {
  const ContactRows& r = pb.rows;
  const Real dt = pb.dt;
  parallel_for(r.size(), [&](std::ptrdiff_t c) {
    const Vec3 rel = r.j[c] != kInvalidIndex ? Vec3(v[r.j[c]] - v[r.i[c]]) : v[r.i[c]];
    phi[c] = r.target_gap[c] + dt * rel.dot(r.normal[c]);
  });
}

void product(const ContactProblem& pb, std::span<const Real> lambda, std::span<Vec3> v,
             std::span<Real> phi) {
  velocities(pb, lambda, v);
  constraint_values(pb, v, phi);
}

Real objective(std::span<const Real> lambda, std::span<const Real> phi, std::span<const Real> b,
               Real* scale) {
  struct Sums {
    Real signed_sum = 0, absolute_sum = 0;
  };
  const Sums sums = parallel_reduce(
      static_cast<std::ptrdiff_t>(lambda.size()), Sums{},
      [&](std::ptrdiff_t c) {
        const Real t = lambda[c] * (phi[c] + b[c]);
        return Sums{t, std::abs(t)};
      },
      [](const Sums& x, const Sums& y) {
        return Sums{x.signed_sum + y.signed_sum, x.absolute_sum + y.absolute_sum};
      });
  if (scale != nullptr) *scale = 0.5 * sums.absolute_sum;
  return 0.5 * sums.signed_sum;
}

StopMeasure stop_measure(std::span<const Real> lambda, std::span<const Real> phi) {
  return parallel_reduce(
      static_cast<std::ptrdiff_t>(lambda.size()), StopMeasure{0, 0},
      [&](std::ptrdiff_t c) {
        return StopMeasure{-phi[c], lambda[c] > 0 ? phi[c] : Real(0)};
      },
      [](const StopMeasure& x, const StopMeasure& y) {
        return StopMeasure{std::max(x.violation, y.violation),
                           std::max(x.active_gap, y.active_gap)};
      });
}

void record_stop(SolverResult& result, int iterations, const StopMeasure& m, Real tolerance) {
  result.iterations = iterations;
  result.violation = m.violation;
  result.active_gap = m.active_gap;
  result.converged = m.converged(tolerance);
}

Real dot(std::span<const Real> a, std::span<const Real> b) {
  return parallel_reduce(
      static_cast<std::ptrdiff_t>(a.size()), Real(0), [&](std::ptrdiff_t c) { return a[c] * b[c]; },
      [](Real x, Real y) { return x + y; });
}

}  // namespace frazil::particles::contact
