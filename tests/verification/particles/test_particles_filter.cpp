// Particles driven by a constant body force (a buoyant "gravity" along x, with Schiller-Naumann
// drag in the quiescent fuel to damp them) against an ideal filter plane (references.md §13):
// they stack up without crossing it (every step: x + r <= x_filter + tol), and at rest the
// filter's total reaction equals the total driving force (to the solver tolerance).
#include <gtest/gtest.h>

#include <cstdio>

#include "particles/analytic_fluid.hpp"
#include "particles/particle_system.hpp"
#include "pour_setup.hpp"

namespace fp = frazil::particles;
namespace ft = frazil::particles::testing;
using frazil::Index;
using frazil::Real;
using frazil::Vec3;

TEST(Filter, StackUpAndReactionBalancesDrivingForce) {
  fp::ParticleSystemConfig c;
  c.dim = 2;
  c.gravity = Vec3(9.81, 0, 0);  // driving force (m - rho_C V) g toward the filter (+x)
  fp::ParticleSystem sys(c);
  const Real height = 5e-3, x_filter = 12e-3;
  fp::Plane bottom, top, filter;
  bottom.normal = Vec3::UnitY();
  top.point = Vec3(0, height, 0);
  top.normal = -Vec3::UnitY();
  filter.point = Vec3(x_filter, 0, 0);
  filter.normal = -Vec3::UnitX();
  filter.name = "filter";
  sys.planes() = {bottom, top, filter};
  // 90 particles on a lattice (columns along x), rotated set-up of the pour.
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> rad(ft::kRMin, ft::kRMax);
  const Real s = 2 * ft::kRMax + 60e-6;
  const int per_col = static_cast<int>(height / s);
  for (int k = 0; k < 90; ++k)
    sys.store().add_with_density(Vec3((k / per_col + 0.5) * s, (k % per_col + 0.5) * s, 0),
                                 Vec3::Zero(), rad(rng), 917);
  fp::AnalyticFluidParams fpar;
  fpar.gravity = c.gravity;
  const fp::AnalyticFluid fluid(fpar);
  const Real dt = 2e-3, tol = 1e-3 * ft::kRMin;
  int step = 0;
  for (; step < 3000; ++step) {
    const auto rep = sys.step(fluid, dt);
    ASSERT_TRUE(rep.converged);
    for (Index p = 0; p < sys.store().size(); ++p)
      ASSERT_LE(sys.store().position()[p].x() + sys.store().radius()[p],
                x_filter + rep.tolerance + 1e-15)
          << step;  // tol = 1e-3 r_min of the particles present, + round-off
    if (step > 50 && ft::mean_speed(sys.store()) < tol / dt) break;
  }
  EXPECT_LT(step, 3000);
  Real drive = 0;
  for (Index p = 0; p < sys.store().size(); ++p)
    drive +=
        (sys.store().mass()[p] - 850 * fp::sphere_volume(sys.store().radius()[p])) * c.gravity.x();
  // Converged reaction at rest (tolerance far below the overlap tolerance, see
  // test_particles_pour).
  fp::ParticleSystemConfig fine_cfg = c;
  fine_cfg.tolerance_relative = 1e-6;
  fine_cfg.max_iterations = 20000;
  fp::ParticleSystem fine(fine_cfg);
  fine.store() = sys.store();
  fine.planes() = sys.planes();
  fp::StepReport rep;
  for (int k = 0; k < 10; ++k) rep = fine.step(fluid, dt);
  EXPECT_TRUE(rep.converged);
  const Vec3 r_filter = fine.plane_reaction()[2];
  std::printf(
      "filter: rest after %d steps; reaction %.6g N vs driving force %.6g N (%d iterations)\n",
      step, -r_filter.x(), drive, rep.iterations);
  EXPECT_NEAR(-r_filter.x() / drive, 1, 1e-3);
  EXPECT_LT(std::abs(fine.plane_reaction()[0].x()) + std::abs(fine.plane_reaction()[1].x()), 1e-12);
}
