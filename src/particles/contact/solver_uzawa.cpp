// Solver `uzawa`: projected gradient on the dual (the paper's eq. 14 with the corrections of
// method.md §3.4: mass-weighted norm, constraint on the current iterate, lambda = force):
//   v^k = v^ + dt M~^-1 G^T lambda^k;  phi^k = D' + dt G v^k;  lambda^(k+1) = max(0, lambda^k - rho
//   phi^k)
// rho = 1.8/lambda_max(A) from power iterations, halved whenever q(lambda) increases (the
// step is then retried); or rho_safe = 1/Gershgorin bound (converges for rho < 2/lambda_max).

#include <algorithm>

#include <vector>
#include "particles/parallel.hpp"

#include "particles/contact/operators.hpp"
#include "particles/contact/solver.hpp"

namespace frazil::particles::contact {

SolverResult solve_uzawa(const ContactProblem& pb, const SolverOptions& opt, std::span<Real> lambda,
                         std::span<Vec3> v, std::span<Real> phi) {
  const auto n = static_cast<std::size_t>(pb.n_rows());
  const int max_it = opt.max_iterations > 0 ? opt.max_iterations : default_max_iterations(opt.kind);
  SolverResult res;
  std::vector<Real> b(n), lam_new(n), phi_new(n);
  std::vector<Vec3> v_new(v.size());
  constraint_values(pb, pb.v_hat, b);
  Real rho;
  if (opt.uzawa_step == UzawaStep::gershgorin) {
    rho = 1 / gershgorin_bound(pb);
  } else {
    const Real lmax = estimate_lambda_max(pb, opt.power_iterations);
    res.products += opt.power_iterations;
    rho = opt.uzawa_factor / lmax;
  }
  for (auto& l : lambda) l = std::max(Real(0), l);
  product(pb, lambda, v, phi);
  ++res.products;
  Real q = objective(lambda, phi, b);
  StopMeasure m = stop_measure(lambda, phi);
  int k = 0;
  while (!m.converged(opt.tolerance) && k < max_it) {
    ++k;
    const auto nn = static_cast<std::ptrdiff_t>(n);
    parallel_for(
        nn, [&](std::ptrdiff_t c) { lam_new[c] = std::max(Real(0), lambda[c] - rho * phi[c]); });
    product(pb, lam_new, v_new, phi_new);
    ++res.products;
    Real scale = 0;
    const Real q_new = objective(lam_new, phi_new, b, &scale);
    if (q_new > q + 1e-10 * scale && opt.uzawa_step == UzawaStep::power) {
      rho *= 0.5;  // q increased: step too long; retry from the same iterate
      continue;
    }
    std::copy(lam_new.begin(), lam_new.end(), lambda.begin());
    std::copy(phi_new.begin(), phi_new.end(), phi.begin());
    std::copy(v_new.begin(), v_new.end(), v.begin());
    q = q_new;
    m = stop_measure(lambda, phi);
  }
  record_stop(res, k, m, opt.tolerance);
  return res;
}

}  // namespace frazil::particles::contact
