// Injection: rate by ice-volume concentration, radii in range, no overlap (with existing
// particles near and far from the patch), reproducible with a seed; the mass-flow table's exact
// integral (a pulse shorter than a step, a ramp) in injected ice volume; reproducible
// distributions (random.hpp); log-normal radii follow their law (median, geometric standard
// deviation, Kolmogorov-Smirnov against the exact CDF), truncated to [r_min, r_max] as
// injection.hpp states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "core/error.hpp"
#include "coupling/injection.hpp"
#include "coupling/mass_flow_table.hpp"
#include "coupling/particle_measure.hpp"
#include "coupling/random.hpp"
#include "mesh/mesh.hpp"

namespace frazil::coupling {
namespace {

// The paper's channel, 10 cm x 2.5 cm: its inlet at x = 0 across y in [0, 0.025].
const mesh::Mesh& channel_mesh() {
  static const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 100, 25});
  return m;
}

InjectionParams channel_inlet() {
  return InjectionParams{};  // patch "inlet"
}

Injector channel_injector(const InjectionParams& p) {
  return Injector(p, InjectionSite(channel_mesh(), p.patch));
}

TEST(Random, UniformMomentsAndFixedSequence) {
  Random a(42), b(42);
  Real s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Real x = a.uniform01();
    ASSERT_EQ(x, b.uniform01());
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.5, 3e-3);  // sigma of the mean 6.5e-4
  EXPECT_NEAR(s2 / n - 0.25, 1.0 / 12, 3e-3);
  // std::mt19937_64's 10000th output is fixed by the standard: 9981545732273789042.
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ull);
}

TEST(Random, NormalMoments) {
  Random a(3);
  Real s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Real x = a.normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 1e-2);
  EXPECT_NEAR(s2 / n, 1.0, 1e-2);
}

TEST(Injection, IceVolumeRateAndNoOverlap) {
  // The paper's feed: 10 000 ppm of ice, U = 0.1 m/s through 2.5 cm (2D: 2.5e-3 m^2/s).
  InjectionParams p = channel_inlet();
  Injector inj = channel_injector(p);
  std::vector<Vec3> x;
  std::vector<Real> r;
  const Real q = 0.1 * 0.025, dt = 1e-3;
  for (int s = 0; s < 1000; ++s) {
    for (Vec3& xi : x) xi[0] += 0.1 * dt;  // carried away at the fluid speed
    for (const NewParticle& np : inj.inject(s * dt, dt, q, x, r)) {
      x.push_back(np.x);
      r.push_back(np.radius);
    }
  }
  const Real target = 1e-2 * q * 1.0;  // ice area fed in 1 s
  const Real one = (1 - p.porosity) * particle_measure(p.r_max, 2);
  EXPECT_LE(std::abs(inj.injected_ice_volume() - target), one);
  EXPECT_EQ(inj.injected(), static_cast<Index>(x.size()));
  // ~ 390 particles/s: E[pi r^2] = pi (r_max^3 - r_min^3)/(3 (r_max - r_min)), ice half of it.
  const Real mean_area =
      3.14159265358979323846 * (std::pow(250e-6, 3) - std::pow(150e-6, 3)) / (3 * 100e-6);
  EXPECT_NEAR(static_cast<Real>(x.size()), target / (0.5 * mean_area), 40);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_GE(r[i], p.r_min);
    EXPECT_LE(r[i], p.r_max);
    EXPECT_GE(x[i][1] - r[i], 0.0);
    EXPECT_LE(x[i][1] + r[i], 0.025);
  }
  // no overlap among the particles injected in the last 10 steps (still in the slab)
  for (std::size_t i = x.size() > 50 ? x.size() - 50 : 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) EXPECT_GE((x[i] - x[j]).norm(), r[i] + r[j]);
}

TEST(Injection, ReproducibleWithSeed) {
  InjectionParams p = channel_inlet();
  Injector a = channel_injector(p), b = channel_injector(p);
  p.seed += 1;
  Injector c = channel_injector(p);
  std::vector<Vec3> none;
  std::vector<Real> nr;
  const auto pa = a.inject(0, 0.1, 2.5e-3, none, nr);
  const auto pb = b.inject(0, 0.1, 2.5e-3, none, nr);
  const auto pc = c.inject(0, 0.1, 2.5e-3, none, nr);
  ASSERT_EQ(pa.size(), pb.size());
  ASSERT_GT(pa.size(), 5u);
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].x, pb[i].x);
    EXPECT_EQ(pa[i].radius, pb[i].radius);
  }
  EXPECT_NE(pa[0].radius, pc[0].radius);
}

// Radii of the first n particles injected with distribution log-normal: a wide inlet and slab
// (1 m x 1 m for ~200 um particles) so placements never collide, fed in steps of ~100.
std::vector<Real> log_normal_radii(Real median, Real sigma, Real r_min, Real r_max, std::size_t n) {
  InjectionParams p;
  p.distribution = RadiusDistribution::log_normal;
  p.log_normal_median = median;
  p.log_normal_sigma = sigma;
  p.r_min = r_min;
  p.r_max = r_max;
  p.depth = 1;
  p.ice_density = 1000;
  // ~100 particles of ice area 0.5 pi median^2 per step of 1 s.
  p.mass_rate = 100 * p.ice_density * 0.5 * 3.14159265358979323846 * median * median;
  static const mesh::Mesh wide = mesh::make_channel_2d({2, 1, 2, 2});  // inlet 1 m wide
  Injector inj(p, InjectionSite(wide, "inlet"));
  std::vector<Real> r;
  const std::vector<Vec3> none;
  const std::vector<Real> nr;
  for (int s = 0; r.size() < n && s < 100000; ++s)
    for (const NewParticle& np : inj.inject(s, 1.0, 0.0, none, nr)) r.push_back(np.radius);
  EXPECT_EQ(inj.deferred(), 0);
  r.resize(std::min(r.size(), n));
  return r;
}

// Log-normal CDF, optionally truncated to [a, b].
Real log_normal_cdf(Real r, Real median, Real sigma) {
  return 0.5 * std::erfc(-std::log(r / median) / (sigma * std::sqrt(2.0)));
}

// Kolmogorov-Smirnov statistic D_n = sup |F_n - F| of the sample against the CDF F.
Real ks_statistic(std::vector<Real> x, const std::function<Real(Real)>& cdf) {
  std::sort(x.begin(), x.end());
  const auto n = static_cast<Real>(x.size());
  Real d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Real f = cdf(x[i]);
    d = std::max({d, static_cast<Real>(i + 1) / n - f, f - static_cast<Real>(i) / n});
  }
  return d;
}

// Asymptotic 1 % critical value of D_n (Kolmogorov distribution: K(1.6276) = 0.99).
Real ks_critical_1pct(std::size_t n) {
  return 1.6276 / std::sqrt(static_cast<Real>(n));
}

TEST(Injection, LogNormalRadiiFollowTheLaw) {
  const Real median = 200e-6, sigma = 0.2;
  const std::size_t n = 10000;
  // r_min, r_max 11.5 sigma away from the median: the truncation removes ~1e-30 of the mass.
  const std::vector<Real> r = log_normal_radii(median, sigma, 2e-5, 2e-3, n);
  ASSERT_EQ(r.size(), n);
  std::vector<Real> lr(n);
  for (std::size_t i = 0; i < n; ++i) lr[i] = std::log(r[i]);
  // Median: the sample median of ln r has standard deviation sigma sqrt(pi / (2 n)) = 2.5e-3;
  // tolerance 4 of them.
  std::vector<Real> sorted = lr;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const Real tol_median = 4 * sigma * std::sqrt(3.14159265358979323846 / (2.0 * n));
  EXPECT_NEAR(sorted[n / 2], std::log(median), tol_median);
  // Geometric standard deviation exp(s), s the standard deviation of ln r: s has standard
  // deviation sigma / sqrt(2 (n - 1)) = 1.4e-3; tolerance 4 of them (on ln GSD = s).
  Real mean = 0;
  for (Real v : lr) mean += v / static_cast<Real>(n);
  Real var = 0;
  for (Real v : lr) var += (v - mean) * (v - mean) / static_cast<Real>(n - 1);
  const Real s = std::sqrt(var);
  EXPECT_NEAR(s, sigma, 4 * sigma / std::sqrt(2.0 * (n - 1)));
  EXPECT_NEAR(std::exp(s), std::exp(sigma), 4 * std::exp(sigma) * sigma / std::sqrt(2.0 * (n - 1)));
  // Kolmogorov-Smirnov against the exact CDF, below the 1 % critical value 0.0163 ...
  const Real d = ks_statistic(r, [&](Real x) { return log_normal_cdf(x, median, sigma); });
  EXPECT_LT(d, ks_critical_1pct(n));
  // ... which has the power to reject a law with sigma 0.25 (D ~ 0.048 expected).
  const Real d_wrong = ks_statistic(r, [&](Real x) { return log_normal_cdf(x, median, 0.25); });
  EXPECT_GT(d_wrong, ks_critical_1pct(n));
  std::printf(
      "  n = %zu: median %.4g m (set %.4g), GSD %.5f (set %.5f), KS D = %.4f "
      "(1 %% critical %.4f; against sigma 0.25: %.4f)\n",
      n, std::exp(sorted[n / 2]), median, std::exp(s), std::exp(sigma), d, ks_critical_1pct(n),
      d_wrong);
}

TEST(Injection, LogNormalRadiiAreTruncatedToTheRange) {
  // injection.hpp: truncated to [r_min, r_max], i.e. the law conditioned on the
  // range (not clipped onto its ends: no atoms at r_min, r_max).
  const Real median = 200e-6, sigma = 0.2, a = 180e-6, b = 230e-6;
  const std::size_t n = 10000;
  const std::vector<Real> r = log_normal_radii(median, sigma, a, b, n);
  ASSERT_EQ(r.size(), n);
  std::size_t at_ends = 0;
  for (Real x : r) {
    EXPECT_GE(x, a);
    EXPECT_LE(x, b);
    if (x == a || x == b) ++at_ends;
  }
  EXPECT_EQ(at_ends, 0u);
  const Real fa = log_normal_cdf(a, median, sigma), fb = log_normal_cdf(b, median, sigma);
  const Real d =
      ks_statistic(r, [&](Real x) { return (log_normal_cdf(x, median, sigma) - fa) / (fb - fa); });
  EXPECT_LT(d, ks_critical_1pct(n));
  // The untruncated law is rejected (its CDF is fa = 0.30 at r_min).
  const Real d_full = ks_statistic(r, [&](Real x) { return log_normal_cdf(x, median, sigma); });
  EXPECT_GT(d_full, ks_critical_1pct(n));
  std::printf("  truncated to [%.3g, %.3g]: KS D = %.4f (untruncated law: %.4f)\n", a, b, d,
              d_full);
}

TEST(Injection, LogNormalRadiiInTheUpperTailFollowTheTruncatedLaw) {
  // [270, 400] um holds 6.6 % of the law (z from 1.50 to 3.47): the sampler inverts the CDF in
  // the mirrored lower tail, one draw per radius.
  const Real median = 200e-6, sigma = 0.2, a = 270e-6, b = 400e-6;
  const std::size_t n = 10000;
  const std::vector<Real> r = log_normal_radii(median, sigma, a, b, n);
  ASSERT_EQ(r.size(), n);
  for (Real x : r) {
    EXPECT_GE(x, a);
    EXPECT_LE(x, b);
  }
  const Real fa = log_normal_cdf(a, median, sigma), fb = log_normal_cdf(b, median, sigma);
  const Real d =
      ks_statistic(r, [&](Real x) { return (log_normal_cdf(x, median, sigma) - fa) / (fb - fa); });
  EXPECT_LT(d, ks_critical_1pct(n));
  // A law with a 10 % larger median is rejected (D ~ 0.074 expected): the test has power.
  const Real ga = log_normal_cdf(a, 1.1 * median, sigma),
             gb = log_normal_cdf(b, 1.1 * median, sigma);
  const Real d_wrong = ks_statistic(
      r, [&](Real x) { return (log_normal_cdf(x, 1.1 * median, sigma) - ga) / (gb - ga); });
  EXPECT_GT(d_wrong, ks_critical_1pct(n));
  std::printf("  upper tail [%.3g, %.3g]: KS D = %.4f (median +10 %%: %.4f)\n", a, b, d, d_wrong);
}

TEST(Injection, LogNormalWithoutMassInTheRangeIsAnError) {
  InjectionParams p = channel_inlet();
  p.distribution = RadiusDistribution::log_normal;
  p.log_normal_median = 1e-3;  // 1 mm median, sigma 0.2: P(r <= 250 um) ~ 1e-12
  EXPECT_THROW(channel_injector(p), InputError);
  EXPECT_EQ(radius_distribution_from_name("log_normal"), RadiusDistribution::log_normal);
  EXPECT_THROW(radius_distribution_from_name("gamma"), InputError);
}

TEST(Injection, BadInputIsAnError) {
  InjectionParams p = channel_inlet();
  p.r_min = 300e-6;
  EXPECT_THROW(channel_injector(p), InputError);
  p = channel_inlet();
  p.porosity = 1.0;
  EXPECT_THROW(channel_injector(p), InputError);
}

// The table's integral over [a, b], against the integrals worked out by hand.
TEST(MassFlowTable, IntegralIsExact) {
  // A ramp 0 -> 2 kg/s over [0, 1] s, then 0: m = 2 t.
  const std::vector<Real> ramp_t{0, 1}, ramp_m{0, 2};
  EXPECT_NEAR(mass_flow_integral(ramp_t, ramp_m, 0.9, 1.2), 1 - 0.81, 1e-15);  // t^2 on [0.9, 1]
  EXPECT_NEAR(mass_flow_integral(ramp_t, ramp_m, 0.2, 0.5), 0.25 - 0.04, 1e-15);
  EXPECT_EQ(mass_flow_integral(ramp_t, ramp_m, -1, 0), 0.0);
  EXPECT_EQ(mass_flow_integral(ramp_t, ramp_m, 1, 3), 0.0);
  EXPECT_NEAR(mass_flow_integral(ramp_t, ramp_m, -5, 5), 1.0, 1e-15);
  // A step up at the first point: 0 before t = 1, 3 kg/s on [1, 2], 0 after.
  const std::vector<Real> step_t{1, 2}, step_m{3, 3};
  EXPECT_NEAR(mass_flow_integral(step_t, step_m, 0.5, 1.5), 1.5, 1e-15);
  EXPECT_EQ(mass_flow_at(step_t, step_m, 0.999), 0.0);
  EXPECT_EQ(mass_flow_at(step_t, step_m, 1.5), 3.0);
  EXPECT_EQ(mass_flow_at(step_t, step_m, 2.001), 0.0);
  EXPECT_NEAR(mass_flow_at(ramp_t, ramp_m, 0.25), 0.5, 1e-15);
  // A trapezoidal pulse of 0.4 ms inside one step of 10 ms: rise 0.1 ms, top 0.2 ms, fall 0.1 ms.
  const std::vector<Real> pulse_t{0.0103, 0.0104, 0.0106, 0.0107}, pulse_m{0, 5, 5, 0};
  EXPECT_NEAR(mass_flow_integral(pulse_t, pulse_m, 0.01, 0.02), 5 * 3e-4, 1e-15);
  EXPECT_EQ(mass_flow_integral(pulse_t, pulse_m, 0.0, 0.01), 0.0);
  EXPECT_EQ(mass_flow_integral(pulse_t, pulse_m, 0.02, 0.03), 0.0);
  // Halfway through the top: the rise and 0.1 ms of the top.
  EXPECT_NEAR(mass_flow_integral(pulse_t, pulse_m, 0.0, 0.0105), 5 * (0.5e-4 + 1e-4), 1e-15);
}

// Runs the injector over [0, t_end] in steps of dt with no particle in the way (the placed ones
// are taken out at once, as if carried away) and returns it.
Injector run_table(const std::vector<Real>& time, const std::vector<Real>& flow, Real dt,
                   Real t_end) {
  InjectionParams p = channel_inlet();
  p.mass_flow_time = time;
  p.mass_flow = flow;
  Injector inj = channel_injector(p);
  const std::vector<Vec3> none;
  const std::vector<Real> nr;
  for (int s = 0; s * dt < t_end; ++s) inj.inject(s * dt, dt, 0.0, none, nr);
  EXPECT_EQ(inj.deferred(), 0);
  return inj;
}

TEST(Injection, MassFlowPulseShorterThanAStepIsInjected) {
  // 0.4 ms of 8 kg/s (per metre of depth) inside the second 10 ms step: 2.4e-3 kg of ice,
  // 2.4e-3 / 917 m^2 of ice area, about 40 particles of mean ice area 6.4e-8 m^2.
  const std::vector<Real> t{0.0103, 0.0104, 0.0106, 0.0107}, m{0, 8, 8, 0};
  const Real dt = 0.01;
  const Injector inj = run_table(t, m, dt, 0.05);
  const Real target = 8 * 3e-4 / 917;
  const Real one = inj.ice_measure(250e-6);  // the budget left is less than one particle
  EXPECT_LE(inj.injected_ice_volume(), target * (1 + 1e-12));
  EXPECT_GT(inj.injected_ice_volume(), target - one);
  EXPECT_GT(inj.injected(), 25);
  // Only the step holding the pulse owes ice.
  EXPECT_EQ(inj.ice_volume_due(0.0, dt, 1.0), 0.0);
  EXPECT_NEAR(inj.ice_volume_due(0.01, dt, 1.0), target, 1e-15 * target);
  EXPECT_EQ(inj.ice_volume_due(0.02, dt, 1.0), 0.0);
}

TEST(Injection, MassFlowRampIsIntegratedExactly) {
  // m = 0.5 t kg/s on [0, 0.2] s then back to 0 at 0.3 s: 0.01 + 0.005 kg in all; steps of 3 ms
  // that do not land on the table's points.
  const std::vector<Real> t{0, 0.2, 0.3}, m{0, 0.1, 0};
  const Real dt = 3e-3;
  const Injector inj = run_table(t, m, dt, 0.4);
  const Real target = (0.5 * 0.2 * 0.1 + 0.5 * 0.1 * 0.1) / 917;
  EXPECT_LE(inj.injected_ice_volume(), target * (1 + 1e-12));
  EXPECT_GT(inj.injected_ice_volume(), target - inj.ice_measure(250e-6));
  // One step across the corner at 0.2 s: 0.5 (0.2^2 - 0.198^2)/2 + the fall's share.
  const Real a = 0.198, b = 0.201;
  const Real rise = 0.25 * (0.2 * 0.2 - a * a);
  const Real fall = (b - 0.2) * (0.1 - 0.5 * (b - 0.2));  // m = 0.1 - (t - 0.2) on the fall
  EXPECT_NEAR(inj.ice_volume_due(a, b - a, 0.0), (rise + fall) / 917, 1e-12 * (rise + fall) / 917);
}

TEST(Injection, MassFlowTableIsCheckedNamingTheField) {
  const auto message = [](InjectionParams p) -> std::string {
    try {
      channel_injector(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  InjectionParams p = channel_inlet();
  p.name = "shower";
  p.mass_flow_time = {0, 1, 2};
  p.mass_flow = {0, 1};
  EXPECT_NE(message(p).find("injector.shower: mass_flow_time and mass_flow must have the same"),
            std::string::npos)
      << message(p);
  p.mass_flow_time = {0};
  p.mass_flow = {1};
  EXPECT_NE(message(p).find("mass_flow_time must have at least 2 points"), std::string::npos)
      << message(p);
  p.mass_flow_time = {0, 1, 1};
  p.mass_flow = {0, 1, 0};
  EXPECT_NE(message(p).find("mass_flow_time must increase"), std::string::npos) << message(p);
  p.mass_flow_time = {0, 1, 2};
  p.mass_flow = {0, -1, 0};
  EXPECT_NE(message(p).find("mass_flow[1]"), std::string::npos) << message(p);
  p.mass_flow = {0, 1, 0};
  EXPECT_EQ(message(p), "");
  p.mass_rate = 1;
  EXPECT_NE(message(p).find("not both"), std::string::npos) << message(p);
}

TEST(Injection, NewParticlesAvoidExistingOnesNearAndFar) {
  // A crowd of existing particles in and around the inlet's slab, and some far off: every new
  // particle is clear of all of them (the pruning of far particles loses none that matter).
  InjectionParams p = channel_inlet();
  p.r_min = 100e-6;
  p.r_max = 300e-6;
  Injector inj = channel_injector(p);
  Random rng(99);
  std::vector<Vec3> x;
  std::vector<Real> r;
  for (int k = 0; k < 120; ++k) {
    x.emplace_back(rng.uniform(-2e-3, 4e-3), rng.uniform(-1e-3, 0.026), 0);
    r.push_back(rng.uniform(50e-6, 400e-6));  // some larger than this injector's r_max
  }
  for (int k = 0; k < 100; ++k) {
    x.emplace_back(rng.uniform(4e-3, 0.1), rng.uniform(0, 0.025), 0);
    r.push_back(rng.uniform(50e-6, 400e-6));
  }
  const auto placed = inj.inject(0, 0.1, 2.5e-3, x, r);
  ASSERT_GT(placed.size(), 10u);
  for (const NewParticle& np : placed)
    for (std::size_t j = 0; j < x.size(); ++j) ASSERT_GE((np.x - x[j]).norm(), np.radius + r[j]);
}

TEST(Injection, PatchNarrowerThanAParticleIsAnErrorNamingIt) {
  const mesh::Mesh narrow = mesh::make_channel_2d({0.01, 4e-4, 10, 1});
  InjectionParams p = channel_inlet();
  try {
    Injector inj(p, InjectionSite(narrow, "inlet"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("patch 'inlet'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace frazil::coupling
