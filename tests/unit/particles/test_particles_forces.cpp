// Drag laws (paper eqs. 4-7, Schiller-Naumann, Di Felice), body forces and added mass,
// checked against the formulas of method.md §3.1-3.3 written independently here as C_D.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "particles/analytic_fluid.hpp"
#include "particles/forces/body_forces.hpp"
#include "particles/forces/drag_di_felice.hpp"
#include "particles/forces/drag_law.hpp"
#include "particles/forces/drag_paper.hpp"
#include "particles/forces/drag_schiller_naumann.hpp"
#include "particles/particle_store.hpp"

namespace fp = frazil::particles;
using frazil::Real;
using frazil::Vec3;

namespace {
constexpr Real kPi = 3.14159265358979323846;
fp::DragInput input(Real d, Real w, Real alpha = 0) {
  fp::DragInput in;
  in.diameter = d;
  in.slip = w;
  in.rho_fluid = 850;
  in.mu_fluid = 1e-3;
  in.solid_fraction = alpha;
  return in;
}
// |F| = C_D/2 rho S w^2  ->  C_D = 2 k w / (rho S w^2) = 2 k / (rho S w)
Real cd_from_k(Real k, const fp::DragInput& in) {
  return 2 * k / (in.rho_fluid * kPi * in.diameter * in.diameter / 4 * in.slip);
}
}  // namespace

TEST(DragLaws, StokesLimit) {
  const auto in = input(20e-6, 1e-6);  // Re = 1.7e-5
  const Real stokes = 3 * kPi * 1e-3 * 20e-6;
  EXPECT_NEAR(fp::drag_schiller_naumann(in) / stokes, 1, 1e-3);
  EXPECT_NEAR(fp::drag_paper(in) / stokes, 1, 1e-3);
}

TEST(DragLaws, SchillerNaumannCoefficient) {
  for (Real re : {0.1, 1.0, 10.0, 100.0, 999.0, 2000.0}) {
    const Real d = 4e-4;
    const auto in = input(d, re * 1e-3 / (850 * d));
    const Real cd = re < 1000 ? 24 / re * (1 + 0.15 * std::pow(re, 0.687)) : 0.44;
    EXPECT_NEAR(cd_from_k(fp::drag_schiller_naumann(in), in) / cd, 1, 1e-12) << re;
  }
}

TEST(DragLaws, PaperCoefficientWithMixtureViscosityAndCap) {
  const Real d = 4e-4, alpha = 0.3, w = 5e-3;
  auto in = input(d, w, alpha);
  const Real mu_m = 1e-3 * std::pow(1 - alpha, -2.5);
  const Real re = 850 * d * w / mu_m;
  const Real cd = 24 / re * (1 + std::pow(re, 0.75) / 10);
  EXPECT_NEAR(cd_from_k(fp::drag_paper(in), in) / cd, 1, 1e-12);
  // Cap: k <= m/dt.
  in.k_cap = 0.5 * fp::drag_paper(in);
  EXPECT_DOUBLE_EQ(fp::drag_paper(in), in.k_cap);
  // 0.44 above Re = 1000.
  auto hi = input(d, 2000 * 1e-3 / (850 * d));
  EXPECT_NEAR(cd_from_k(fp::drag_paper(hi), hi), 0.44, 1e-12);
}

TEST(DragLaws, DiFeliceHinderedDrag) {
  const Real d = 4e-4, w = 5e-3;
  for (Real alpha : {0.0, 0.2, 0.5}) {
    const auto in = input(d, w, alpha);
    const Real eps = 1 - alpha;
    const Real re = 850 * eps * w * d / 1e-3;
    const Real cd0 = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
    const Real chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2) / 2);
    const Real f = 0.5 * cd0 * 850 * kPi * d * d / 4 * eps * eps * w * w * std::pow(eps, -chi);
    EXPECT_NEAR(fp::drag_di_felice(in) * w / f, 1, 1e-12) << alpha;
  }
  EXPECT_TRUE(std::isfinite(fp::drag_di_felice(input(d, 0.0, 0.3))));
  EXPECT_GT(fp::drag_di_felice(input(d, 0.0, 0.3)), 0);
}

TEST(DragLaws, RegistryNamesAndErrors) {
  EXPECT_EQ(fp::drag_law_from_name("paper"), fp::DragLaw::paper);
  EXPECT_EQ(fp::drag_law_from_name("schiller_naumann"), fp::DragLaw::schiller_naumann);
  EXPECT_EQ(fp::drag_law_from_name("di_felice"), fp::DragLaw::di_felice);
  EXPECT_EQ(fp::drag_law_name(fp::DragLaw::di_felice), "di_felice");
  try {
    fp::drag_law_from_name("stokes");
    FAIL();
  } catch (const frazil::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("schiller_naumann"), std::string::npos);
  }
}

TEST(BodyForces, ArchimedesEqualsHydrostaticPressureGradient) {
  fp::AnalyticFluidParams fp_params;
  fp::AnalyticFluid fluid(fp_params);
  const std::vector<Real> r{2e-4};
  const Real rho_p = 917;
  const std::vector<Real> m{rho_p * fp::sphere_volume(r[0])};
  std::vector<fp::FluidSample> s{fluid.at(Vec3::Zero(), frazil::kInvalidIndex)};
  std::vector<Vec3> fa(1), fpg(1);
  const Vec3 g(0, -9.81, 0);
  fp::body_forces(fp::BuoyancyModel::archimedes, g, 850, r, m, s, fa);
  fp::body_forces(fp::BuoyancyModel::pressure_gradient, g, 850, r, m, s, fpg);
  const Real expected = (rho_p - 850) * fp::sphere_volume(r[0]) * -9.81;
  EXPECT_NEAR(fa[0].y() / expected, 1, 1e-14);
  EXPECT_NEAR(fpg[0].y() / expected, 1, 1e-12);
  // Added mass: m_eff = m + C_A rho_C V; for ice in fuel ~46 % of m at C_A = 0.5.
  std::vector<Real> me(1);
  fp::effective_masses(0.5, 850, r, m, me);
  EXPECT_NEAR(me[0] / m[0] - 1, 0.5 * 850 / 917, 1e-14);
}

TEST(AnalyticFluid, ShearAndUniform) {
  fp::AnalyticFluidParams p;
  p.flow = fp::AnalyticFlow::linear_shear;
  p.shear_rate = 3;
  EXPECT_DOUBLE_EQ(fp::AnalyticFluid(p).at(Vec3(0, 2, 0), -1).velocity.x(), 6);
  p.flow = fp::AnalyticFlow::uniform;
  p.velocity = Vec3(1, 2, 3);
  EXPECT_DOUBLE_EQ(fp::AnalyticFluid(p).at(Vec3(5, 5, 5), -1).velocity.z(), 3);
}
