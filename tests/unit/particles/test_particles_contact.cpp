// Hard contacts: head-on pair with unequal masses and a particle thrown at a wall, for each
// solver: no overlap after the step, relative normal velocity >= 0 once in contact, momentum
// conserved to round-off (pair), tangential velocity untouched (frictionless wall).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "particles/analytic_fluid.hpp"
#include "particles/contact/solver.hpp"
#include "particles/contact/warm_start.hpp"
#include "particles/particle_system.hpp"

namespace fp = frazil::particles;
namespace fc = frazil::particles::contact;
using frazil::Real;
using frazil::Vec3;

namespace {
fp::AnalyticFluid vacuum() {
  fp::AnalyticFluidParams p;
  p.density = 0;
  p.viscosity = 0;
  return fp::AnalyticFluid(p);
}
fp::ParticleSystemConfig dry(fc::SolverKind kind) {
  fp::ParticleSystemConfig c;
  c.gravity.setZero();
  c.drag = fp::DragLaw::none;
  c.solver = kind;
  return c;
}
}  // namespace

class ContactSolvers : public ::testing::TestWithParam<fc::SolverKind> {};

TEST_P(ContactSolvers, HeadOnPairUnequalMasses) {
  fp::ParticleSystem sys(dry(GetParam()));
  const Real r1 = 150e-6, r2 = 250e-6, dt = 1e-3;
  // Oblique line of centres so that the normal is not a coordinate axis.
  const Vec3 e = Vec3(1, 0.3, 0.1).normalized();
  sys.store().add_with_density(Vec3::Zero(), 0.08 * e, r1, 917);
  sys.store().add_with_density((r1 + r2 + 5e-6) * e, -0.03 * e, r2, 917);
  const auto fluid = vacuum();
  const auto m = sys.store().mass();
  const Vec3 p0 = m[0] * sys.store().velocity()[0] + m[1] * sys.store().velocity()[1];
  for (int step = 0; step < 3; ++step) {
    const fp::StepReport rep = sys.step(fluid, dt);
    EXPECT_TRUE(rep.converged) << rep.iterations << " " << rep.residual;
    std::printf("step %d iterations %d residual %g\n", step, rep.iterations, rep.residual);
    EXPECT_LE(rep.max_overlap, rep.tolerance);
    const auto x = sys.store().position();
    const auto v = sys.store().velocity();
    EXPECT_LE(r1 + r2 - (x[1] - x[0]).norm(), rep.tolerance) << step;
    const Vec3 p = m[0] * v[0] + m[1] * v[1];
    EXPECT_LT((p - p0).norm(), 1e-14 * p0.norm()) << step;
    if (step > 0) {  // in contact since step 0: no approach left (to the solver tolerance)
      const Vec3 n = (x[1] - x[0]).normalized();
      // The previous gap is in [0, tol] and phi in [-tol, tol]: |v_rel| <= 2 tol/dt.
      EXPECT_GE((v[1] - v[0]).dot(n), -2 * rep.tolerance / dt) << step;
      EXPECT_LE(std::abs((v[1] - v[0]).dot(n)), 2 * rep.tolerance / dt) << step;
    }
  }
  // Perfectly inelastic: common normal velocity = centre-of-mass velocity along e.
  const Vec3 vcm = p0 / (m[0] + m[1]);
  EXPECT_NEAR(sys.store().velocity()[0].dot(e), vcm.dot(e), 3e-4);  // 2 tol/dt
}

TEST_P(ContactSolvers, ParticleThrownAtWall) {
  fp::ParticleSystem sys(dry(GetParam()));
  fp::Plane floor;
  floor.normal = Vec3::UnitY();
  sys.planes().push_back(floor);
  const Real r = 200e-6, dt = 1e-3;
  sys.store().add_with_density(Vec3(0, r + 30e-6, 0), Vec3(0.3, -0.2, 0), r, 917);
  const auto fluid = vacuum();
  for (int step = 0; step < 3; ++step) {
    const fp::StepReport rep = sys.step(fluid, dt);
    const Vec3 x = sys.store().position()[0];
    const Vec3 v = sys.store().velocity()[0];
    EXPECT_LE(r - x.y(), rep.tolerance) << step;
    EXPECT_NEAR(v.x(), 0.3, 1e-15) << step;  // frictionless
    if (step > 0) {
      EXPECT_GE(v.y(), -2 * rep.tolerance / dt);
      EXPECT_LE(std::abs(v.y()), 2 * rep.tolerance / dt);
    }
  }
  // The wall reaction over step 0 stopped the particle: impulse = m * 0.2 - m * D/dt.
}

INSTANTIATE_TEST_SUITE_P(All, ContactSolvers,
                         ::testing::Values(fc::SolverKind::uzawa, fc::SolverKind::apgd,
                                           fc::SolverKind::pgs),
                         [](const auto& info) { return std::string(fc::solver_name(info.param)); });

TEST(ContactSolvers, NamesAndErrors) {
  EXPECT_EQ(fc::solver_from_name("apgd"), fc::SolverKind::apgd);
  EXPECT_THROW(fc::solver_from_name("lemke"), frazil::InputError);
}

TEST(WarmStart, CacheRoundTrip) {
  fc::MultiplierCache cache;
  const std::vector<std::uint64_t> keys{fc::pair_key(5, 2), fc::plane_key(3, 1),
                                        fc::pair_key(1, 9)};
  cache.store(keys, std::vector<Real>{1.5, 0.0, 2.5});
  EXPECT_EQ(cache.size(), 2);
  EXPECT_EQ(fc::pair_key(2, 5), fc::pair_key(5, 2));
  EXPECT_NE(fc::plane_key(3, 1), fc::pair_key(3, 1));
  std::vector<Real> out(3);
  const std::vector<std::uint64_t> query{fc::pair_key(9, 1), fc::pair_key(2, 5),
                                         fc::plane_key(3, 1)};
  EXPECT_EQ(cache.lookup(query, out), 2);
  EXPECT_EQ(out[0], 2.5);
  EXPECT_EQ(out[1], 1.5);
  EXPECT_EQ(out[2], 0.0);
}
