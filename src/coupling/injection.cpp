#include "coupling/injection.hpp"

#include <string>

#include "core/error.hpp"
#include "coupling/particle_measure.hpp"

namespace frazil::coupling {

RadiusDistribution radius_distribution_from_name(std::string_view name) {
  if (name == "uniform") return RadiusDistribution::uniform;
  if (name == "log_normal") return RadiusDistribution::log_normal;
  throw InputError("unknown radius distribution '" + std::string(name) +
                   "'; valid: uniform, log_normal");
}

void InjectionParams::validate(int dim) const {
  auto fail = [](const std::string& m) { throw InputError("coupling.injection: " + m); };
  if (concentration_ppm < 0 || concentration_ppm >= 1e6)
    fail("concentration_ppm must be in [0, 1e6)");
  if (mass_rate < 0) fail("mass_rate must be >= 0");
  if (!(ice_density > 0)) fail("ice_density must be > 0");
  if (porosity < 0 || porosity >= 1) fail("porosity must be in [0, 1)");
  if (!(r_min > 0 && r_max >= r_min)) fail("radii must satisfy 0 < r_min <= r_max");
  if (!(slab_thickness > 0)) fail("slab_thickness must be > 0");
  if (max_attempts < 1) fail("max_attempts must be >= 1");
  for (int i = 1; i < dim; ++i)
    if (!(cross_hi[i] - cross_lo[i] > 2 * r_max)) fail("inlet narrower than a particle");
}

Injector::Injector(const InjectionParams& params, int dim)
    : p_(params), dim_(dim), rng_(params.seed) {
  p_.validate(dim);
  next_radius_ = draw_radius();
}

Real Injector::ice_measure(Real r) const {
  return (1 - p_.porosity) * particle_measure(r, dim_);
}

Real Injector::draw_radius() {
  if (p_.distribution == RadiusDistribution::uniform) return rng_.uniform(p_.r_min, p_.r_max);
  for (int k = 0; k < 1000; ++k) {
    const Real r = rng_.log_normal(std::log(p_.log_normal_median), p_.log_normal_sigma);
    if (r >= p_.r_min && r <= p_.r_max) return r;
  }
  throw InputError(
      "coupling.injection: log-normal radius distribution has (almost) no mass in [r_min, r_max]");
}

std::vector<NewParticle> Injector::inject(Real t, Real dt, Real q, std::span<const Vec3> x,
                                          std::span<const Real> radius) {
  std::vector<NewParticle> out;
  if (t >= p_.stop_time) return out;
  const Real ice_rate =
      p_.mass_rate > 0 ? p_.mass_rate / p_.ice_density : p_.concentration_ppm * 1e-6 * q;
  budget_ += ice_rate * dt;
  // Nearby existing particles (inside the slab region, plus a margin).
  const Real x_hi = p_.x0 + p_.slab_thickness + 4 * p_.r_max;
  std::vector<Index> near;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i][0] < x_hi) near.push_back(static_cast<Index>(i));
  while (budget_ >= ice_measure(next_radius_)) {
    const Real r = next_radius_;
    bool placed = false;
    Vec3 pos = Vec3::Zero();
    for (int a = 0; a < p_.max_attempts && !placed; ++a) {
      pos[0] = p_.x0 + r + rng_.uniform(0, p_.slab_thickness);
      for (int i = 1; i < dim_; ++i) pos[i] = rng_.uniform(p_.cross_lo[i] + r, p_.cross_hi[i] - r);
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
      break;  // the slab is crowded: keep the budget for the next step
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
