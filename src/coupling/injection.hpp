#pragma once
// Particle injection through a boundary patch and the count bookkeeping (paper §2.3, §4).
//
// Rate, one of: a mass-flow table of ice (kg/s against time, per unit depth in 2D; linear
// between points, 0 outside, integrated exactly over each step: mass_flow_table.hpp), a
// constant mass rate of ice (kg/s), or a volume concentration of ice in the fluid fed through
// the injector's own patch (ppm, ice volume (1 - eps_p) V_p per fluid volume: method.md §4.7 —
// the paper's 10 000 ppm of water is read as ice volume). The fed fluid volume rate is the
// patch's inflow (InjectionSite::inflow; m^2/s per unit depth in 2D, where a particle's volume
// per unit depth is its disk area pi r^2, method.md §4.2). An ice-volume budget accumulates
// each step; a particle is added whenever the budget covers the next particle (its radius is
// drawn in advance), so the injected volume follows the rate to within one particle.
// Radii: uniform in [r_min, r_max] (paper) or log-normal (median, sigma) truncated to
// [r_min, r_max] (the law conditioned on the range, drawn by inverting its CDF); at least
// kMinLogNormalFractionInRange of the law must lie in the range, or the law is not what the
// user meant. Positions: InjectionSite::sample — uniform by area over the patch, r + U(0, depth)
// inside it along the face's inward normal, clear of the patch's rim by r — rejected if
// overlapping any particle already there (up to max_attempts; otherwise the particle waits for
// the next step). Velocity: the local fluid velocity (paper assumption 4), supplied by the
// caller. Seed fixed: std::mt19937_64 + own distributions (random.hpp), so runs are bit-for-bit
// reproducible across library versions.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "coupling/injection_site.hpp"
#include "coupling/random.hpp"

namespace frazil::coupling {

enum class RadiusDistribution { uniform, log_normal };
RadiusDistribution radius_distribution_from_name(std::string_view name);

struct InjectionParams {
  std::string name;                // the injector's name, in messages (empty: coupling.injection)
  std::string patch = "inlet";     // the boundary patch the particles enter through
  Real concentration_ppm = 10000;  // ice volume per fluid volume fed through the patch, ppm
  Real mass_rate = 0;              // kg/s of ice (per unit depth in 2D); > 0 overrides ppm
  // Ice mass flow against time (s, kg/s; per unit depth in 2D); given, it overrides both rates.
  std::vector<Real> mass_flow_time, mass_flow;
  Real ice_density = 917;  // kg/m^3
  Real porosity = 0.5;     // intra-particle porosity eps_p
  RadiusDistribution distribution = RadiusDistribution::uniform;
  Real r_min = 150e-6, r_max = 250e-6;  // m
  Real log_normal_median = 200e-6, log_normal_sigma = 0.2;
  Real depth = 1e-3;  // m: particles start r + U(0, depth) inside the patch
  int max_attempts = 50;
  Real stop_time = 1e300;  // no injection after this time
  std::uint64_t seed = 20140401;
  void validate() const;  // InputError naming the field
  // Fraction of the (untruncated) log-normal law inside [r_min, r_max].
  Real log_normal_fraction_in_range() const;
  // What messages start with: "coupling.injection" or "injector.<name>".
  std::string what() const;
};

inline constexpr Real kMinLogNormalFractionInRange = 0.05;

struct NewParticle {
  Vec3 x;
  Real radius;
};

class Injector {
 public:
  // InputError naming the field of a wrong parameter, or the patch if an axis-aligned slab
  // (injection_site.hpp) is narrower than a particle.
  Injector(const InjectionParams& params, InjectionSite site);
  // Particles to add over a step of dt at time t, fed volume rate q through the patch (m^3/s or
  // m^2/s in 2D; read by the ppm rate only), avoiding overlap with `x`, `radius` (existing
  // particles).
  std::vector<NewParticle> inject(Real t, Real dt, Real fed_volume_rate, std::span<const Vec3> x,
                                  std::span<const Real> radius);
  Index injected() const { return injected_; }
  Real injected_ice_volume() const { return ice_volume_; }  // m^3 (m^2 in 2D)
  Index deferred() const { return deferred_; }              // placements postponed (crowded)
  // Ice volume (2D: area) owed for the step [t, t + dt] at fed volume rate q.
  Real ice_volume_due(Real t, Real dt, Real fed_volume_rate) const;
  const InjectionParams& params() const { return p_; }
  const InjectionSite& site() const { return site_; }
  // Ice volume (2D: area) of a particle of radius r.
  Real ice_measure(Real r) const;

  // What carries from one call to the next (checkpoints): the generator, the volume budget,
  // the radius drawn in advance and the counts.
  struct State {
    std::string random;  // Random::state()
    Real budget = 0, next_radius = 0, ice_volume = 0;
    Index injected = 0, deferred = 0;
  };
  State state() const;
  // InputError if state.random is not a generator state.
  void restore(const State& state);

 private:
  Real draw_radius();
  InjectionParams p_;
  InjectionSite site_;
  int dim_;
  Random rng_;
  Real budget_ = 0;
  Real next_radius_ = 0;
  Index injected_ = 0, deferred_ = 0;
  Real ice_volume_ = 0;
};

}  // namespace frazil::coupling
