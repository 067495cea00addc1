// Cell-list candidates against brute force, 2D (z ignored) and 3D, and plane candidates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "core/error.hpp"
#include "particles/neighbour/candidates.hpp"

namespace fp = frazil::particles;
using frazil::Index;
using frazil::Real;
using frazil::Vec3;

class CellGridTest : public ::testing::TestWithParam<int> {};

TEST_P(CellGridTest, MatchesBruteForce) {
  const int dim = GetParam();
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> pos(0, 6e-3), rad(150e-6, 250e-6);
  const int n = 600;
  std::vector<Vec3> x(n);
  std::vector<Real> r(n);
  for (int p = 0; p < n; ++p) {
    x[p] = Vec3(pos(rng), pos(rng), dim == 3 ? pos(rng) : 0.0);
    r[p] = rad(rng);
  }
  const Real delta = 30e-6;
  fp::CellGrid grid;
  grid.build(x, 2 * 250e-6 + delta, dim);
  fp::ContactCandidates cand;
  fp::find_pair_candidates(grid, x, r, delta, cand);
  std::set<std::pair<Index, Index>> found;
  for (Index c = 0; c < cand.n_pairs(); ++c) {
    EXPECT_LT(cand.pair_i[c], cand.pair_j[c]);
    const Vec3 d = x[cand.pair_j[c]] - x[cand.pair_i[c]];
    EXPECT_NEAR(cand.pair_gap[c], d.norm() - r[cand.pair_i[c]] - r[cand.pair_j[c]], 1e-15);
    EXPECT_NEAR((cand.pair_normal[c] - d / d.norm()).norm(), 0, 1e-15);
    EXPECT_TRUE(found.insert({cand.pair_i[c], cand.pair_j[c]}).second) << "duplicate";
  }
  std::set<std::pair<Index, Index>> brute;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((x[j] - x[i]).norm() - r[i] - r[j] < delta) brute.insert({i, j});
  EXPECT_GT(brute.size(), 50u);
  EXPECT_EQ(found, brute);
  // Order() is a permutation sorted by cell.
  std::vector<Index> seen(n, 0);
  for (Index p : grid.order()) ++seen[p];
  for (int p = 0; p < n; ++p) EXPECT_EQ(seen[p], 1);
  for (std::size_t s = 1; s < grid.order().size(); ++s)
    EXPECT_LE(grid.cell_of_particle()[grid.order()[s - 1]],
              grid.cell_of_particle()[grid.order()[s]]);
}

INSTANTIATE_TEST_SUITE_P(Dims, CellGridTest, ::testing::Values(2, 3));

TEST(CellGrid, NonFinitePositionIsARunErrorNotAHang) {
  for (const Real bad :
       {std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity()}) {
    std::vector<Vec3> x{Vec3(0, 0, 0), Vec3(1e-3, bad, 0), Vec3(2e-3, 0, 0)};
    fp::CellGrid grid;
    try {
      grid.build(x, 5e-4, 2);
      FAIL() << "accepted a non-finite position";
    } catch (const frazil::RunError& e) {
      EXPECT_NE(std::string(e.what()).find("particle 1 has a non-finite position"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(PlaneCandidates, GapsSieveAndOutside) {
  std::vector<fp::Plane> planes(2);
  planes[0].point = Vec3::Zero();
  planes[0].normal = Vec3::UnitY();
  planes[1].point = Vec3(1e-2, 0, 0);
  planes[1].normal = -Vec3::UnitX();
  planes[1].interaction = fp::PlaneInteraction::sieve;
  planes[1].cut_diameter = 400e-6;
  const std::vector<Vec3> x{Vec3(5e-3, 210e-6, 0), Vec3(1e-2 - 160e-6, 5e-3, 0),
                            Vec3(1e-2 - 260e-6, 5e-3, 0), Vec3(3e-3, -1e-4, 0)};
  const std::vector<Real> r{200e-6, 150e-6, 250e-6, 200e-6};
  const std::vector<fp::ParticleState> st(4, fp::ParticleState::free);
  fp::ContactCandidates cand;
  Index outside = 0;
  fp::find_plane_candidates(planes, x, r, st, 20e-6, cand, outside);
  EXPECT_EQ(outside, 1);                // particle 3 is below the floor
  ASSERT_EQ(cand.boundary.size(), 2u);  // particle 0 on the floor, particle 2 on the sieve
  EXPECT_EQ(cand.boundary[0].particle, 0);
  EXPECT_NEAR(cand.boundary[0].gap, 10e-6, 1e-15);
  EXPECT_EQ(cand.boundary[1].particle, 2);  // particle 1 (d = 300 um < cut) passes
  EXPECT_NEAR(cand.boundary[1].gap, 10e-6, 1e-15);
}
