#include "coupling/drag_adapter.hpp"

#include <algorithm>
#include <cmath>

namespace frazil::coupling {

namespace {
constexpr Real kPiA = 3.14159265358979323846;
}

Real schiller_naumann_k(Real mu, Real d, Real rho, Real slip) {
  const Real re = rho * d * slip / mu;
  const Real f = re < 1000 ? 1 + 0.15 * std::pow(re, 0.687) : 0.44 * re / 24;
  return 3 * kPiA * mu * d * f;
}

ViscosityForDrag viscosity_for_drag(Real k, Real d, Real rho, Real slip) {
  ViscosityForDrag out;
  const Real c = 3 * kPiA * d;
  const Real rds = rho * d * slip;
  if (rds <= 0) {  // no slip: Stokes k = 3 pi mu d exactly
    out.mu = k / c;
    return out;
  }
  // mu >= mu_lo keeps Re < 1000 (the branch that depends on mu).
  const Real mu_lo = rds / 1000 * (1 + 1e-12);
  if (k <= schiller_naumann_k(mu_lo, d, rho, slip)) {
    out.mu = mu_lo;
    out.ok = false;
    return out;
  }
  Real lo = mu_lo, hi = k / c;  // k(hi) >= k since f >= 1
  Real mu = hi;
  for (int it = 0; it < 100; ++it) {
    const Real g = schiller_naumann_k(mu, d, rho, slip) - k;
    if (std::abs(g) <= 1e-13 * k) break;
    if (g > 0)
      hi = mu;
    else
      lo = mu;
    const Real re = rds / mu;
    const Real dg = c * (1 + 0.15 * 0.313 * std::pow(re, 0.687));  // dk/dmu
    Real next = mu - g / dg;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    mu = next;
  }
  out.mu = mu;
  return out;
}

}  // namespace frazil::coupling
