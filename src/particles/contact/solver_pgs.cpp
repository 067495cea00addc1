// Solver `pgs`: projected Gauss-Seidel / SOR (method.md §3.5; Cryer 1971, Mangasarian 1977).
// One iteration = a forward and a backward sweep over the rows (symmetric GS), each row
//   phi_c = D'_c + dt (v_j - v_i).e_c;  A_cc = dt^2 (1/m_i + 1/m_j);
//   lambda_c <- max(0, lambda_c - omega phi_c / A_cc), velocities of i and j updated at once.
// The stopping test is evaluated on the velocities after each symmetric sweep. Sequential.

#include <algorithm>
#include <vector>

#include "particles/contact/operators.hpp"
#include "particles/contact/solver.hpp"

namespace frazil::particles::contact {

namespace {
inline void relax_row(const ContactProblem& pb, Index c, Real omega, std::span<Real> lambda,
                      std::span<Vec3> v) {
  const ContactRows& r = pb.rows;
  const Index i = r.i[c], j = r.j[c];
  const Vec3& e = r.normal[c];
  const Real dt = pb.dt;
  const Real wi = pb.inv_mass[i];
  const Real wj = j != kInvalidIndex ? pb.inv_mass[j] : 0;
  const Real rel = j != kInvalidIndex ? (v[j] - v[i]).dot(e) : v[i].dot(e);
  const Real phi = r.target_gap[c] + dt * rel;
  const Real a_cc = dt * dt * (wi + wj);
  const Real l_new = std::max(Real(0), lambda[c] - omega * phi / a_cc);
  const Real dl = l_new - lambda[c];
  lambda[c] = l_new;
  if (j != kInvalidIndex) {
    v[i] -= (dt * dl * wi) * e;
    v[j] += (dt * dl * wj) * e;
  } else {
    v[i] += (dt * dl * wi) * e;
  }
}
}  // namespace

SolverResult solve_pgs(const ContactProblem& pb, const SolverOptions& opt, std::span<Real> lambda,
                       std::span<Vec3> v, std::span<Real> phi) {
  const Index n = pb.n_rows();
  const int max_it = opt.max_iterations > 0 ? opt.max_iterations : default_max_iterations(opt.kind);
  SolverResult res;
  for (auto& l : lambda) l = std::max(Real(0), l);
  product(pb, lambda, v, phi);
  ++res.products;
  StopMeasure m = stop_measure(lambda, phi);
  int k = 0;
  while (!m.converged(opt.tolerance) && k < max_it) {
    ++k;
    for (Index c = 0; c < n; ++c) relax_row(pb, c, opt.pgs_relaxation, lambda, v);
    for (Index c = n - 1; c >= 0; --c) relax_row(pb, c, opt.pgs_relaxation, lambda, v);
    res.products += 2;
    constraint_values(pb, v, phi);
    m = stop_measure(lambda, phi);
  }
  // Rebuild v from lambda exactly (removes the round-off drift of incremental updates).
  product(pb, lambda, v, phi);
  m = stop_measure(lambda, phi);
  record_stop(res, k, m, opt.tolerance);
  return res;
}

}  // namespace frazil::particles::contact
