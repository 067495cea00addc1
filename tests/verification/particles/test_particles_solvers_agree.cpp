// Uzawa, APGD and PGS on the same problems (method.md §3.4 "Non-uniqueness of forces"):
// - a dense hyperstatic 2D pack (hexagonal lattice, radii 190-200 um, resting on a floor
//   between walls, pushed down): same end-of-step velocities (unique: strictly convex primal)
//   and same resultants (wall reactions, total contact force per particle);
// - an isostatic vertical chain of unequal spheres on the floor: same individual forces,
//   equal to the analytic ones (each contact carries the weight of the particles above).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "particles/analytic_fluid.hpp"
#include "particles/particle_system.hpp"
#include "pour_setup.hpp"

namespace fp = frazil::particles;
namespace fc = frazil::particles::contact;
namespace ft = frazil::particles::testing;
using frazil::Index;
using frazil::Real;
using frazil::Vec3;

namespace {
fp::AnalyticFluid vacuum() {
  fp::AnalyticFluidParams p;
  p.density = 0;
  p.viscosity = 0;
  return fp::AnalyticFluid(p);
}

struct Solved {
  std::vector<Vec3> v, f;
  std::vector<Vec3> reaction;
  std::vector<Real> lambda;
  int iterations;
};

Solved solve_dense(fc::SolverKind kind) {
  fp::ParticleSystemConfig c;
  c.dim = 2;
  c.drag = fp::DragLaw::none;
  c.solver = kind;
  c.tolerance_relative = 1e-6;
  c.max_iterations = 200000;
  c.warm_start = false;
  c.detection_distance = 80e-6;
  fp::ParticleSystem sys(c);
  const int cols = 16, rows = 12;
  const Real s = 400e-6, width = cols * s + 0.5 * s;
  ft::add_box(sys, width, 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(0, 1);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const Vec3 x((i + 0.5 + 0.5 * (j % 2)) * s, 200e-6 + j * s * std::sqrt(3.0) / 2, 0);
      sys.store().add_with_density(x, Vec3(0.01 * (u(rng) - 0.5), -0.05 * (0.5 + u(rng)), 0),
                                   200e-6 * (1 - 0.03 * u(rng)), 917);
    }
  const fp::StepReport rep = sys.solve_velocities(vacuum(), 1e-3);
  EXPECT_TRUE(rep.converged) << fc::solver_name(kind) << " " << rep.iterations << " "
                             << rep.residual;
  std::printf("%s: dense 2D pack, %d rows, %d active, %d iterations, residual %.3g m\n",
              std::string(fc::solver_name(kind)).c_str(), rep.n_rows, rep.n_active, rep.iterations,
              rep.residual);
  Solved out;
  out.v.assign(sys.next_velocity().begin(), sys.next_velocity().end());
  out.f.assign(sys.contact_force().begin(), sys.contact_force().end());
  out.reaction.resize(3);
  fc::plane_reactions(sys.contact_rows(), sys.multipliers(), 3, out.reaction);
  out.iterations = rep.iterations;
  return out;
}
}  // namespace

TEST(SolversAgree, DensePackVelocitiesAndResultants) {
  const Solved ref = solve_dense(fc::SolverKind::apgd);
  Real vscale = 0, fscale = 0;
  for (const Vec3& v : ref.v) vscale = std::max(vscale, v.norm());
  for (const Vec3& f : ref.f) fscale = std::max(fscale, f.norm());
  vscale = std::max(vscale, 0.01);
  for (fc::SolverKind k : {fc::SolverKind::uzawa, fc::SolverKind::pgs}) {
    const Solved s = solve_dense(k);
    Real dv = 0, df = 0;
    for (std::size_t p = 0; p < ref.v.size(); ++p) {
      dv = std::max(dv, (s.v[p] - ref.v[p]).norm());
      df = std::max(df, (s.f[p] - ref.f[p]).norm());
    }
    EXPECT_LT(dv, 1e-4 * vscale) << fc::solver_name(k);
    EXPECT_LT(df, 1e-3 * fscale) << fc::solver_name(k);
    for (int w = 0; w < 3; ++w)
      EXPECT_LT((s.reaction[w] - ref.reaction[w]).norm(), 1e-4 * ref.reaction[0].norm())
          << fc::solver_name(k) << " wall " << w;
  }
}

TEST(SolversAgree, IsostaticChainForces) {
  const int n = 10;
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> rad(ft::kRMin, ft::kRMax);
  std::vector<Real> r(n);
  for (auto& x : r) x = rad(rng);
  for (fc::SolverKind k : {fc::SolverKind::uzawa, fc::SolverKind::apgd, fc::SolverKind::pgs}) {
    fp::ParticleSystemConfig c;
    c.dim = 2;
    c.drag = fp::DragLaw::none;
    c.solver = k;
    c.tolerance_relative = 1e-10;  // force error ~ n tol/(g dt^2) = 1.5e-8 relative
    c.max_iterations = 1000000;
    fp::ParticleSystem sys(c);
    fp::Plane floor;
    sys.planes().push_back(floor);
    Real y = 0;
    for (int p = 0; p < n; ++p) {
      y += r[p];
      sys.store().add_with_density(Vec3(0, y, 0), Vec3::Zero(), r[p], 917);
      y += r[p];
    }
    const fp::StepReport rep = sys.step(vacuum(), 1e-3);
    EXPECT_TRUE(rep.converged);
    // Expected force in contact (p-1, p) = weight of particles p..n-1; floor = all.
    const auto m = sys.store().mass();
    const auto& net = sys.contact_network();
    ASSERT_EQ(net.size(), n) << fc::solver_name(k);
    for (Index c2 = 0; c2 < net.size(); ++c2) {
      const Index lowest =
          net.id_j[c2] == frazil::kInvalidIndex ? 0 : std::max(net.id_i[c2], net.id_j[c2]);
      Real w = 0;
      for (int p = lowest; p < n; ++p) w += m[p] * 9.81;
      EXPECT_NEAR(net.force[c2] / w, 1, 1e-6) << fc::solver_name(k) << " contact " << c2;
    }
    for (const Vec3& v : sys.store().velocity())
      EXPECT_LT(v.norm(), n * rep.tolerance / 1e-3);  // sum of n gaps within tol
  }
}
