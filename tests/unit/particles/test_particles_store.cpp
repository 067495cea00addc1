// Particle store: SoA spans, swap-and-pop removal, reorder by permutation, input checks.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "particles/particle_store.hpp"

namespace fp = frazil::particles;
using frazil::Index;
using frazil::Vec3;

TEST(ParticleStore, AddAssignsIdsAndSpansSeeData) {
  fp::ParticleStore s;
  for (int k = 0; k < 5; ++k) s.add(Vec3(k, 0, 0), Vec3(0, k, 0), 1e-4 * (k + 1), 1e-9 * (k + 1));
  ASSERT_EQ(s.size(), 5);
  EXPECT_EQ(s.id()[3], 3);
  EXPECT_EQ(s.position()[4].x(), 4.0);
  s.velocity()[2] = Vec3(7, 8, 9);
  EXPECT_EQ(s.velocity()[2].y(), 8.0);
  EXPECT_EQ(s.state()[0], fp::ParticleState::free);
}

TEST(ParticleStore, SwapAndPopMovesLastIntoHole) {
  fp::ParticleStore s;
  for (int k = 0; k < 4; ++k) s.add(Vec3(k, 0, 0), Vec3::Zero(), 1e-4, 1e-9 * (k + 1));
  s.remove(1);
  ASSERT_EQ(s.size(), 3);
  EXPECT_EQ(s.id()[1], 3);  // the last particle took slot 1
  EXPECT_EQ(s.position()[1].x(), 3.0);
  EXPECT_DOUBLE_EQ(s.mass()[1], 4e-9);
  s.state()[0] = fp::ParticleState::escaped;
  s.state()[2] = fp::ParticleState::escaped;
  EXPECT_EQ(s.remove_state(fp::ParticleState::escaped), 2);
  ASSERT_EQ(s.size(), 1);
  EXPECT_EQ(s.id()[0], 3);
  // New ids never reuse removed ones.
  EXPECT_EQ(s.add(Vec3::Zero(), Vec3::Zero(), 1e-4, 1e-9), 1);
  EXPECT_EQ(s.id()[1], 4);
}

TEST(ParticleStore, ReorderAppliesPermutationToEveryArray) {
  fp::ParticleStore s;
  for (int k = 0; k < 4; ++k)
    s.add(Vec3(k, 0, 0), Vec3(0, k, 0), 1e-4 * (k + 1), 1e-9 * (k + 1), 0.1 * k);
  const std::vector<Index> perm{2, 0, 3, 1};
  s.reorder(perm);
  for (int k = 0; k < 4; ++k) {
    const int old = perm[k];
    EXPECT_EQ(s.id()[k], old);
    EXPECT_EQ(s.position()[k].x(), old);
    EXPECT_EQ(s.velocity()[k].y(), old);
    EXPECT_DOUBLE_EQ(s.radius()[k], 1e-4 * (old + 1));
    EXPECT_DOUBLE_EQ(s.porosity()[k], 0.1 * old);
  }
}

TEST(ParticleStore, RejectsNonPhysicalInput) {
  fp::ParticleStore s;
  EXPECT_THROW(s.add(Vec3::Zero(), Vec3::Zero(), -1e-4, 1e-9), frazil::InputError);
  EXPECT_THROW(s.add(Vec3::Zero(), Vec3::Zero(), 1e-4, 0), frazil::InputError);
  EXPECT_THROW(s.add(Vec3::Zero(), Vec3::Zero(), 1e-4, 1e-9, 1.0), frazil::InputError);
}

TEST(ParticleStore, PorousDensityAndVolume) {
  // method.md §4.7: rho_eff = (1 - eps) rho_ice + eps rho_C; excess 33.5 kg/m^3 at eps = 0.5.
  EXPECT_NEAR(fp::effective_density(917, 850, 0.5) - 850, 33.5, 1e-12);
  EXPECT_NEAR(fp::sphere_volume(2.0), 32.0 / 3.0 * 3.14159265358979323846, 1e-12);
}
