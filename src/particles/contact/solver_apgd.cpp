// Solver `apgd`: accelerated projected gradient descent (Nesterov) with backtracking on the
// local Lipschitz constant and adaptive restart, as in Mazhar, Heyn, Tasora & Negrut,
// ACM TOG 34(3) 2015 and Project Chrono's ChSolverAPGD (method.md §3.6), on the Jacobi-scaled
// dual problem: lambda = S mu, S = diag(A)^-1/2 (A_cc = dt^2 (1/m_i + 1/m_j), > 0 for every
// row), min_{mu >= 0} 1/2 mu^T (S A S) mu + (S b)^T mu, whose diagonal is 1. The scaling keeps
// the projection onto lambda >= 0 a clip and the stopping test (on phi, unscaled) unchanged; it
// pays where the effective contact masses (k dt in a deposit) spread widely
// (docs/performance/particles.md). In mu:
//   g = A y + b;  mu' = max(0, y - g/L), L doubled until the quadratic upper bound holds;
//   theta' = (-theta^2 + theta sqrt(theta^2 + 4))/2, beta = theta(1 - theta)/(theta^2 + theta');
//   y' = mu' + beta (mu' - mu); restart (y' = mu', theta' = 1) if g.(mu' - mu) > 0;
//   L <- 0.9 L.  The iterate with the smallest residual is returned.
// 2 products with A per iteration (1 after a restart), plus one per backtracking step.

#include <algorithm>

#include <cmath>
#include <vector>
#include "particles/parallel.hpp"

#include "particles/contact/operators.hpp"
#include "particles/contact/solver.hpp"

namespace frazil::particles::contact {

SolverResult solve_apgd(const ContactProblem& pb, const SolverOptions& opt, std::span<Real> lambda,
                        std::span<Vec3> v, std::span<Real> phi) {
  const auto n = static_cast<std::size_t>(pb.n_rows());
  const auto nn = static_cast<std::ptrdiff_t>(n);
  const int max_it = opt.max_iterations > 0 ? opt.max_iterations : default_max_iterations(opt.kind);
  SolverResult res;
  std::vector<Real> s(n), b(n), mu(n), g_mu(n), y(n), g_y(n), mu_new(n), g_new(n), best(n), diff(n),
      lam(n), phi_w(n);
  std::vector<Vec3> vs(v.size());
  const ContactRows& r = pb.rows;
  parallel_for(nn, [&](std::ptrdiff_t c) {
    const Real w = pb.inv_mass[r.i[c]] + (r.j[c] != kInvalidIndex ? pb.inv_mass[r.j[c]] : 0);
    const Real a_cc = pb.dt * pb.dt * w;
    s[c] = a_cc > 0 ? 1 / std::sqrt(a_cc) : 1;
  });
  constraint_values(pb, pb.v_hat, b);
  parallel_for(nn, [&](std::ptrdiff_t c) { b[c] *= s[c]; });
  // g = S phi(S m) = S A S m + S b, one product; phi_w receives phi (for the stopping test:
  // m_c > 0 exactly where lambda_c > 0).
  auto gradient = [&](std::span<const Real> m, std::span<Real> g) {
    parallel_for(nn, [&](std::ptrdiff_t c) { lam[c] = s[c] * m[c]; });
    product(pb, lam, vs, phi_w);
    parallel_for(nn, [&](std::ptrdiff_t c) { g[c] = s[c] * phi_w[c]; });
    ++res.products;
  };

  parallel_for(nn, [&](std::ptrdiff_t c) { mu[c] = std::max(Real(0), lambda[c]) / s[c]; });
  gradient(mu, g_mu);
  StopMeasure m = stop_measure(mu, phi_w);
  Real best_res = m.residual();
  std::copy(mu.begin(), mu.end(), best.begin());
  int k = 0;
  if (!m.converged(opt.tolerance)) {
    // Local Lipschitz estimate L = |A (mu - mu^)| / |mu - mu^|, mu^ = mu + 1.
    std::vector<Real> ones(n, 1.0), a1(n);
    gradient(ones, a1);
    for (std::size_t c = 0; c < n; ++c) a1[c] -= b[c];
    Real L = std::sqrt(dot(a1, a1) / static_cast<Real>(n));
    if (!(L > 0)) L = 1;
    Real theta = 1;
    std::copy(mu.begin(), mu.end(), y.begin());
    std::copy(g_mu.begin(), g_mu.end(), g_y.begin());
    Real q_y = objective(y, g_y, b);
    while (k < max_it) {
      ++k;
      Real q_new = 0;
      for (int bt = 0; bt < 60; ++bt) {
        const Real t = 1 / L;
        parallel_for(nn,
                     [&](std::ptrdiff_t c) { mu_new[c] = std::max(Real(0), y[c] - t * g_y[c]); });
        gradient(mu_new, g_new);
        Real scale = 0;
        q_new = objective(mu_new, g_new, b, &scale);
        for (std::size_t c = 0; c < n; ++c) diff[c] = mu_new[c] - y[c];
        const Real bound = q_y + dot(g_y, diff) + 0.5 * L * dot(diff, diff);
        if (q_new <= bound + 1e-10 * scale) break;
        L *= 2;
      }
      m = stop_measure(mu_new, phi_w);
      if (m.residual() < best_res) {
        best_res = m.residual();
        std::copy(mu_new.begin(), mu_new.end(), best.begin());
      }
      if (m.converged(opt.tolerance)) break;
      const Real theta_new = (-theta * theta + theta * std::sqrt(theta * theta + 4)) / 2;
      const Real beta = theta * (1 - theta) / (theta * theta + theta_new);
      for (std::size_t c = 0; c < n; ++c) diff[c] = mu_new[c] - mu[c];
      const bool restart = dot(g_y, diff) > 0;
      if (restart) {
        std::copy(mu_new.begin(), mu_new.end(), y.begin());
        std::copy(g_new.begin(), g_new.end(), g_y.begin());
        q_y = q_new;
        theta = 1;
      } else {
        parallel_for(nn, [&](std::ptrdiff_t c) { y[c] = mu_new[c] + beta * diff[c]; });
        gradient(y, g_y);
        q_y = objective(y, g_y, b);
        theta = theta_new;
      }
      std::copy(mu_new.begin(), mu_new.end(), mu.begin());
      L *= 0.9;
    }
  }
  parallel_for(nn, [&](std::ptrdiff_t c) { lambda[c] = s[c] * best[c]; });
  product(pb, lambda, v, phi);
  m = stop_measure(lambda, phi);
  record_stop(res, k, m, opt.tolerance);
  return res;
}

}  // namespace frazil::particles::contact
