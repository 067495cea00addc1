// Lid-driven cavity, Re = 100, against Ghia, Ghia & Shin (1982) Tables I-II (references.md §1).
// Gate (fluid issue): max |u - u_Ghia| <= 0.01 on 64^2; asserted here for the order-1 path
// (the gate is for order >= 2, not available until src/mls is wired). Also: the
// converged steady solution does not depend on the under-relaxation (method.md §2.3 test).
#include <gtest/gtest.h>

#include <cstdio>

#include "cavity_run.hpp"

namespace frazil::fluid {
namespace {

TEST(CavityRe100, Order1Quads64MatchesGhia) {
  const testing::CavityResult r = testing::run_cavity(64, 100.0);
  std::printf("cavity Re=100 64^2 order 1: max|du| = %.4f, max|dv| = %.4f, %d iterations\n",
              r.max_du, r.max_dv, r.iterations);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.max_du, 0.01);
  EXPECT_LE(r.max_dv, 0.01);
}

TEST(CavityRe100, ConvergedSolutionIndependentOfRelaxation) {
  const testing::CavityResult a = testing::run_cavity(24, 100.0, false, 0.5, 0.5, 1e-11);
  const testing::CavityResult b = testing::run_cavity(24, 100.0, false, 0.9, 0.1, 1e-11);
  EXPECT_TRUE(a.converged);
  EXPECT_TRUE(b.converged);
  // Same discrete solution: the Ghia deviations agree to the outer tolerance level.
  EXPECT_NEAR(a.max_du, b.max_du, 1e-7);
  EXPECT_NEAR(a.max_dv, b.max_dv, 1e-7);
}

}  // namespace
}  // namespace frazil::fluid
