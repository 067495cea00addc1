// Injection (issue 8 §5): rate by ice-volume concentration, radii in range, no overlap,
// reproducible with a seed; reproducible distributions (random.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "coupling/injection.hpp"
#include "coupling/particle_measure.hpp"
#include "coupling/random.hpp"

namespace frazil::coupling {
namespace {

InjectionParams channel_inlet() {
  InjectionParams p;
  p.cross_lo = Vec3(0, 0, 0);
  p.cross_hi = Vec3(0, 0.025, 0);
  return p;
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
  Injector inj(p, 2);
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
  Injector a(p, 2), b(p, 2);
  p.seed += 1;
  Injector c(p, 2);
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

TEST(Injection, BadInputIsAnError) {
  InjectionParams p = channel_inlet();
  p.r_min = 300e-6;
  EXPECT_THROW(Injector(p, 2), InputError);
  p = channel_inlet();
  p.porosity = 1.0;
  EXPECT_THROW(Injector(p, 2), InputError);
}

}  // namespace
}  // namespace frazil::coupling
