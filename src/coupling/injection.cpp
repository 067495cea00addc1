#include "coupling/injection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "coupling/mass_flow_table.hpp"
#include "coupling/particle_measure.hpp"

namespace frazil::coupling {

RadiusDistribution radius_distribution_from_name(std::string_view name) {
  if (name == "uniform") return RadiusDistribution::uniform;
  if (name == "log_normal") return RadiusDistribution::log_normal;
  throw InputError("unknown radius distribution '" + std::string(name) +
                   "'; valid: uniform, log_normal");
}

std::string InjectionParams::what() const {
  return name.empty() ? "coupling.injection" : "injector." + name;
}

void InjectionParams::validate() const {
  auto fail = [&](const std::string& m) { throw InputError(what() + ": " + m); };
  if (patch.empty()) fail("patch must name a boundary patch");
  if (concentration_ppm < 0 || concentration_ppm >= 1e6)
    fail("concentration_ppm must be in [0, 1e6)");
  if (mass_rate < 0) fail("mass_rate must be >= 0");
  if (!mass_flow_time.empty() || !mass_flow.empty()) {
    validate_mass_flow_table(mass_flow_time, mass_flow, what());
    if (mass_rate > 0) fail("give mass_rate or the mass_flow table, not both");
  }
  if (!(ice_density > 0)) fail("ice_density must be > 0");
  if (porosity < 0 || porosity >= 1) fail("porosity must be in [0, 1)");
  if (!(r_min > 0 && r_max >= r_min)) fail("radii must satisfy 0 < r_min <= r_max");
  if (!(depth > 0)) fail("depth must be > 0");
  if (max_attempts < 1) fail("max_attempts must be >= 1");
  if (distribution == RadiusDistribution::log_normal) {
    if (!(log_normal_median > 0 && log_normal_sigma > 0))
      fail("log_normal_median and log_normal_sigma must be > 0");
    if (!(log_normal_fraction_in_range() >= kMinLogNormalFractionInRange))
      fail("less than 5 % of the log-normal radius law lies in [r_min, r_max]");
  }
}

Real InjectionParams::log_normal_fraction_in_range() const {
  const auto cdf = [&](Real r) {
    return 0.5 * std::erfc(-std::log(r / log_normal_median) / (log_normal_sigma * std::sqrt(2.0)));
  };
  return cdf(r_max) - cdf(r_min);
}

Injector::Injector(const InjectionParams& params, InjectionSite site)
    : p_(params), site_(std::move(site)), dim_(site_.dim()), rng_(params.seed) {
  p_.validate();
  if (!(site_.slab_width() > 2 * p_.r_max))
    throw InputError(
        p_.what() + ": patch '" + site_.patch() + "' (" + std::to_string(site_.slab_width()) +
        " m across) is narrower than a particle (" + std::to_string(2 * p_.r_max) + " m)");
  next_radius_ = draw_radius();
}

Real Injector::ice_measure(Real r) const {
  return (1 - p_.porosity) * particle_measure(r, dim_);
}

Injector::State Injector::state() const {
  return {rng_.state(), budget_, next_radius_, ice_volume_, injected_, deferred_};
}

void Injector::restore(const State& s) {
  if (!rng_.restore(s.random))
    throw InputError(p_.what() + ": the random generator's state is not readable");
  budget_ = s.budget;
  next_radius_ = s.next_radius;
  ice_volume_ = s.ice_volume;
  injected_ = s.injected;
  deferred_ = s.deferred;
}

namespace {

// Standard normal CDF and its inverse. The inverse starts from Acklam's rational approximation
// (relative error 1.2e-9) and takes one Halley step on erfc, which brings it to round-off.
Real normal_cdf(Real z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

Real normal_quantile(Real u) {
  static constexpr Real a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                               -2.759285104469687e+02, 1.383577518672690e+02,
                               -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr Real b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                               -1.556989798598866e+02, 6.680131188771972e+01,
                               -1.328068155288572e+01};
  static constexpr Real c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                               -2.400758277161838e+00, -2.549732539343734e+00,
                               4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr Real d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
  constexpr Real kLow = 0.02425;
  Real z;
  if (u < kLow || u > 1 - kLow) {
    const Real q = std::sqrt(-2 * std::log(u < kLow ? u : 1 - u));
    z = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    if (u > 1 - kLow) z = -z;
  } else {
    const Real q = u - 0.5, r = q * q;
    z = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const Real e = normal_cdf(z) - u;
  const Real g = e * std::sqrt(2 * std::numbers::pi) * std::exp(z * z / 2);
  return std::isfinite(g) ? z - g / (1 + z * g / 2) : z;  // no step where the density underflows
}

}  // namespace

// Log-normal radii truncated to [r_min, r_max] by inverting the truncated CDF: one draw per
// radius, whatever the fraction of the law in the range. The normal variable is drawn in the
// lower tail (z <= 0 side, by symmetry) so that a range far in the upper tail keeps its digits.
Real Injector::draw_radius() {
  if (p_.distribution == RadiusDistribution::uniform) return rng_.uniform(p_.r_min, p_.r_max);
  const Real mu = std::log(p_.log_normal_median), sigma = p_.log_normal_sigma;
  Real z_lo = (std::log(p_.r_min) - mu) / sigma, z_hi = (std::log(p_.r_max) - mu) / sigma;
  const bool mirrored = z_lo > 0;
  if (mirrored) {
    const Real lo = -z_hi;
    z_hi = -z_lo;
    z_lo = lo;
  }
  const Real f_lo = normal_cdf(z_lo), f_hi = normal_cdf(z_hi);
  if (!(f_hi > f_lo))
    throw InputError(p_.what() +
                     ": the log-normal radius law has no representable mass in [r_min, r_max]");
  const Real u = f_lo + (f_hi - f_lo) * rng_.uniform01();
  const Real z = u <= 0 ? z_lo : u >= 1 ? z_hi : std::clamp(normal_quantile(u), z_lo, z_hi);
  const Real r = std::exp(mu + sigma * (mirrored ? -z : z));
  return std::clamp(r, p_.r_min, p_.r_max);
}

Real Injector::ice_volume_due(Real t, Real dt, Real q) const {
  if (!p_.mass_flow_time.empty())
    return mass_flow_integral(p_.mass_flow_time, p_.mass_flow, t, t + dt) / p_.ice_density;
  const Real ice_rate =
      p_.mass_rate > 0 ? p_.mass_rate / p_.ice_density : p_.concentration_ppm * 1e-6 * q;
  return ice_rate * dt;
}

std::vector<NewParticle> Injector::inject(Real t, Real dt, Real q, std::span<const Vec3> x,
                                          std::span<const Real> radius) {
  std::vector<NewParticle> out;
  if (t >= p_.stop_time) return out;
  budget_ += ice_volume_due(t, dt, q);
  // Existing particles that a new one can touch. A new particle lies within r + depth of the
  // patch, so one at x_j overlaps it only if x_j lies within r_j + 2 r_max + depth; one r_max
  // more is margin for rounding. The pruning changes no outcome, only the work.
  const Real reach = p_.depth + 3 * p_.r_max;
  std::vector<Index> near;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (site_.near_patch(x[i], reach + radius[i])) near.push_back(static_cast<Index>(i));
  while (budget_ >= ice_measure(next_radius_)) {
    const Real r = next_radius_;
    bool placed = false;
    Vec3 pos = Vec3::Zero();
    for (int a = 0; a < p_.max_attempts && !placed; ++a) {
      const std::optional<Vec3> candidate = site_.sample(r, p_.depth, rng_);
      if (!candidate) continue;  // too close to the patch's rim: a failed attempt
      pos = *candidate;
      placed = true;
      for (Index j : near)
        if ((x[j] - pos).norm() < radius[j] + r) {
          placed = false;
          break;
        }
      for (const NewParticle& o : out)
        if ((o.x - pos).norm() < o.radius + r) {
          placed = false;
          break;
        }
    }
    if (!placed) {
      ++deferred_;
      break;  // the patch is crowded: keep the budget for the next step
    }
    out.push_back({pos, r});
    budget_ -= ice_measure(r);
    ice_volume_ += ice_measure(r);
    ++injected_;
    next_radius_ = draw_radius();
  }
  return out;
}

}  // namespace frazil::coupling
