// Solid-fraction deposition (method.md §4.1): conservation sum_c alpha_c V_c = sum_p M_p to
// round-off, weights summing to one, cap counted, zero flux of the smoothing across the filter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/particle_measure.hpp"
#include "coupling/solid_fraction.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"

namespace frazil::coupling {
namespace {

struct Cloud {
  std::vector<Vec3> x;
  std::vector<Real> r;
};

// Random non-overlapping disks/balls inside [lo + r, hi - r].
Cloud random_cloud(int dim, const Vec3& lo, const Vec3& hi, int n, Real r_min, Real r_max) {
  std::mt19937_64 g(7);
  auto u = [&](Real a, Real b) { return a + (b - a) * (static_cast<Real>(g() >> 11) * 0x1.0p-53); };
  Cloud c;
  for (int tries = 0; static_cast<int>(c.x.size()) < n && tries < 100000; ++tries) {
    const Real r = u(r_min, r_max);
    Vec3 p = Vec3::Zero();
    for (int i = 0; i < dim; ++i) p[i] = u(lo[i] + r, hi[i] - r);
    bool ok = true;
    for (std::size_t k = 0; k < c.x.size() && ok; ++k) ok = (c.x[k] - p).norm() >= c.r[k] + r;
    if (ok) {
      c.x.push_back(p);
      c.r.push_back(r);
    }
  }
  return c;
}

Real measure_sum(const Cloud& c, int dim) {
  Real s = 0;
  for (Real r : c.r) s += particle_measure(r, dim);
  return s;
}

Real deposited_sum(const mesh::Mesh& m, const std::vector<Real>& a) {
  Real s = 0;
  for (Index k = 0; k < m.n_cells(); ++k) s += a[k] * m.cell_volume(k);
  return s;
}

struct Case {
  DepositionMethod method;
  Real bandwidth;
  bool triangles;
};

class Conservation2D : public ::testing::TestWithParam<Case> {};

TEST_P(Conservation2D, VolumeToRoundOff) {
  const Case cs = GetParam();
  mesh::ChannelSpec spec{0.02, 0.01, 20, 10};
  spec.triangles = cs.triangles;
  spec.filter_x = 0.01;
  const mesh::Mesh m = mesh::make_channel_2d(spec);
  const mesh::PointLocator loc(m);
  DepositionParams dp;
  dp.method = cs.method;
  dp.smoothing_bandwidth = cs.bandwidth;
  SolidFraction sf(m, loc, dp);
  const Cloud c = random_cloud(2, Vec3(0, 0, 0), Vec3(0.02, 0.01, 0), 300, 150e-6, 250e-6);
  std::vector<Index> host(c.x.size(), kInvalidIndex);
  const DepositionReport rep = sf.deposit(c.x, c.r, host);
  const Real expect = measure_sum(c, 2);
  EXPECT_NEAR(rep.particle_measure, expect, 1e-15 * expect);
  EXPECT_NEAR(deposited_sum(m, sf.alpha_raw()), expect, 1e-12 * expect);
  for (Index p = 0; p < sf.n_particles(); ++p) {
    Real w = 0;
    for (Real x : sf.weights_of(p)) w += x;
    EXPECT_NEAR(w, 1.0, 1e-14);
    EXPECT_TRUE(loc.contains(host[p], c.x[p]));
  }
  // distribute() of a unit quantity conserves the count, like alpha.
  std::vector<Real> ones(c.x.size(), 1.0), per_cell;
  sf.distribute(std::span<const Real>(ones), per_cell);
  Real tot = 0;
  for (Real v : per_cell) tot += v;
  EXPECT_NEAR(tot, static_cast<Real>(c.x.size()), 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Methods, Conservation2D,
                         ::testing::Values(Case{DepositionMethod::divided_volume, 0, false},
                                           Case{DepositionMethod::divided_volume, 0, true},
                                           Case{DepositionMethod::centroid, 0, false},
                                           Case{DepositionMethod::divided_volume, 1e-3, false}));

TEST(Deposition, Conservation3D) {
  mesh::BoxSpec spec{Vec3(0, 0, 0), Vec3(0.01, 0.005, 0.005), 10, 5, 5};
  const mesh::Mesh m = mesh::make_box_3d(spec);
  const mesh::PointLocator loc(m);
  DepositionParams dp;
  dp.quadrature_points = 64;
  SolidFraction sf(m, loc, dp);
  const Cloud c = random_cloud(3, Vec3(0, 0, 0), Vec3(0.01, 0.005, 0.005), 200, 150e-6, 250e-6);
  std::vector<Index> host(c.x.size(), kInvalidIndex);
  sf.deposit(c.x, c.r, host);
  const Real expect = measure_sum(c, 3);
  EXPECT_NEAR(deposited_sum(m, sf.alpha_raw()), expect, 1e-12 * expect);
}

TEST(Deposition, DividedVolumeSplitsAParticleOnAFaceByArea) {
  // A disk centred on a vertical face between two cells: half of its area on each side,
  // to the quadrature's symmetry error (sunflower points, 256 of them: < 1 %).
  const mesh::Mesh m = mesh::make_channel_2d({0.002, 0.001, 2, 1});
  const mesh::PointLocator loc(m);
  DepositionParams dp;
  dp.quadrature_points = 256;
  SolidFraction sf(m, loc, dp);
  std::vector<Vec3> x{Vec3(0.001, 0.0005, 0)};
  std::vector<Real> r{200e-6};
  std::vector<Index> host{kInvalidIndex};
  sf.deposit(x, r, host);
  ASSERT_EQ(sf.cells_of(0).size(), 2u);
  EXPECT_NEAR(sf.weights_of(0)[0], 0.5, 0.01);
}

TEST(Deposition, CapIsCountedNotSilent) {
  // One 1 mm cell (area 1e-6 m^2) holding two (overlapping) disks of r = 0.49 mm:
  // alpha = 2 pi r^2 / 1e-6 = 1.509 > 0.9 (deposition does not care about overlaps).
  const mesh::Mesh m = mesh::make_channel_2d({0.001, 0.001, 1, 1});
  const mesh::PointLocator loc(m);
  SolidFraction sf(m, loc, DepositionParams{});
  EXPECT_EQ(sf.alpha_cap(), 0.90);
  std::vector<Vec3> x{Vec3(0.0005, 0.0005, 0), Vec3(0.0005, 0.0005, 0)};
  std::vector<Real> r{0.49e-3, 0.49e-3};
  std::vector<Index> host{kInvalidIndex, kInvalidIndex};
  const DepositionReport rep = sf.deposit(x, r, host);
  const Real a = 2 * 3.14159265358979323846 * 0.49e-3 * 0.49e-3 / 1e-6;
  EXPECT_NEAR(sf.alpha_raw()[0], a, 1e-12);
  EXPECT_EQ(rep.capped_cells, 1);
  EXPECT_EQ(sf.alpha()[0], 0.90);
}

TEST(Deposition, SmoothingDoesNotLeakThroughTheFilter) {
  mesh::ChannelSpec spec{0.02, 0.01, 20, 10};
  spec.filter_x = 0.01;
  const mesh::Mesh m = mesh::make_channel_2d(spec);
  const mesh::PointLocator loc(m);
  DepositionParams dp;
  dp.smoothing_bandwidth = 3e-3;
  SolidFraction sf(m, loc, dp);
  const Cloud c = random_cloud(2, Vec3(0.005, 0, 0), Vec3(0.01, 0.01, 0), 200, 150e-6, 250e-6);
  std::vector<Index> host(c.x.size(), kInvalidIndex);
  sf.deposit(c.x, c.r, host);
  Real downstream = 0, near_upstream = 0;
  for (Index k = 0; k < m.n_cells(); ++k) {
    if (m.cell_centroid(k)[0] > 0.01) downstream += sf.alpha_raw()[k];
    if (m.cell_centroid(k)[0] < 0.005) near_upstream += sf.alpha_raw()[k];
  }
  EXPECT_LE(downstream, 1e-14);
  EXPECT_GT(near_upstream, 1e-3);  // it does smooth (upstream, across x = 5 mm)
  const Real expect = measure_sum(c, 2);
  EXPECT_NEAR(deposited_sum(m, sf.alpha_raw()), expect, 1e-12 * expect);
}

}  // namespace
}  // namespace frazil::coupling
