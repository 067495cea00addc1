// Solver `apgd`: accelerated projected gradient descent (Nesterov) with backtracking on the
// local Lipschitz constant and adaptive restart, as in Mazhar, Heyn, Tasora & Negrut,
// ACM TOG 34(3) 2015 and Project Chrono's ChSolverAPGD (method.md §3.6):
//   g = A y + b;  lambda' = max(0, y - g/L), L doubled until the quadratic upper bound holds;
//   theta' = (-theta^2 + theta sqrt(theta^2 + 4))/2, beta = theta(1 - theta)/(theta^2 + theta');
//   y' = lambda' + beta (lambda' - lambda); restart (y' = lambda', theta' = 1) if
//   g.(lambda' - lambda) > 0;  L <- 0.9 L.  The iterate with the smallest residual is returned.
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
  std::vector<Real> b(n), y(n), g_y(n), lam_new(n), g_new(n), best(n), diff(n);
  std::vector<Vec3> vs(v.size());
  constraint_values(pb, pb.v_hat, b);

  for (auto& l : lambda) l = std::max(Real(0), l);
  std::vector<Real> g_lam(n);
  product(pb, lambda, vs, g_lam);
  ++res.products;
  StopMeasure m = stop_measure(lambda, g_lam);
  Real best_res = m.residual();
  std::copy(lambda.begin(), lambda.end(), best.begin());
  int k = 0;
  if (!m.converged(opt.tolerance)) {
    // Local Lipschitz estimate L = |A (lambda - lambda^)| / |lambda - lambda^|, lambda^ = lambda
    // + 1.
    std::vector<Real> ones(n, 1.0), a1(n);
    product(pb, ones, vs, a1);
    ++res.products;
    for (std::size_t c = 0; c < n; ++c) a1[c] -= b[c];
    Real L = std::sqrt(dot(a1, a1) / static_cast<Real>(n));
    if (!(L > 0)) L = 1;
    Real theta = 1;
    std::copy(lambda.begin(), lambda.end(), y.begin());
    std::copy(g_lam.begin(), g_lam.end(), g_y.begin());
    Real q_y = objective(y, g_y, b);
    while (k < max_it) {
      ++k;
      Real q_new = 0;
      for (int bt = 0; bt < 60; ++bt) {
        const Real t = 1 / L;
        parallel_for(nn,
                     [&](std::ptrdiff_t c) { lam_new[c] = std::max(Real(0), y[c] - t * g_y[c]); });
        product(pb, lam_new, vs, g_new);
        ++res.products;
        Real scale = 0;
        q_new = objective(lam_new, g_new, b, &scale);
        for (std::size_t c = 0; c < n; ++c) diff[c] = lam_new[c] - y[c];
        const Real bound = q_y + dot(g_y, diff) + 0.5 * L * dot(diff, diff);
        if (q_new <= bound + 1e-10 * scale) break;
        L *= 2;
      }
      m = stop_measure(lam_new, g_new);
      if (m.residual() < best_res) {
        best_res = m.residual();
        std::copy(lam_new.begin(), lam_new.end(), best.begin());
      }
      if (m.converged(opt.tolerance)) break;
      const Real theta_new = (-theta * theta + theta * std::sqrt(theta * theta + 4)) / 2;
      const Real beta = theta * (1 - theta) / (theta * theta + theta_new);
      for (std::size_t c = 0; c < n; ++c) diff[c] = lam_new[c] - lambda[c];
      const bool restart = dot(g_y, diff) > 0;
      if (restart) {
        std::copy(lam_new.begin(), lam_new.end(), y.begin());
        std::copy(g_new.begin(), g_new.end(), g_y.begin());
        q_y = q_new;
        theta = 1;
      } else {
        parallel_for(nn, [&](std::ptrdiff_t c) { y[c] = lam_new[c] + beta * diff[c]; });
        product(pb, y, vs, g_y);
        ++res.products;
        q_y = objective(y, g_y, b);
        theta = theta_new;
      }
      std::copy(lam_new.begin(), lam_new.end(), lambda.begin());
      L *= 0.9;
    }
  }
  std::copy(best.begin(), best.end(), lambda.begin());
  product(pb, lambda, v, phi);
  m = stop_measure(lambda, phi);
  record_stop(res, k, m, opt.tolerance);
  return res;
}

}  // namespace frazil::particles::contact
