// Interpolation (method.md §4.3) and the momentum-exchange bookkeeping (§4.4) on synthetic data.
#include <gtest/gtest.h>

#include "coupling/interpolation.hpp"
#include "coupling/momentum_exchange.hpp"
#include "coupling/particle_measure.hpp"
#include "coupling/solid_fraction.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"

namespace frazil::coupling {
namespace {

fluid::VectorField linear_field(const mesh::Mesh& m, const Mat3& g, const Vec3& u0) {
  fluid::VectorField u(m.n_cells());
  for (Index c = 0; c < m.n_cells(); ++c) u.set(c, u0 + g * m.cell_centroid(c));
  return u;
}

TEST(Interpolation, TaylorIsExactForLinearFields) {
  for (bool tri : {false, true}) {
    mesh::ChannelSpec spec{0.01, 0.005, 10, 5};
    spec.triangles = tri;
    const mesh::Mesh m = mesh::make_channel_2d(spec);
    const mesh::PointLocator loc(m);
    Mat3 g = Mat3::Zero();
    g << 2, -1, 0, 0.5, 3, 0, 0, 0, 0;
    const Vec3 u0(0.1, -0.2, 0);
    VelocityInterpolator taylor(m, InterpolationKind::taylor),
        host(m, InterpolationKind::host_cell);
    const fluid::VectorField u = linear_field(m, g, u0);
    taylor.update(u);
    host.update(u);
    Real host_err = 0;
    for (Real x = 0.0003; x < 0.01; x += 0.00071)
      for (Real y = 0.0002; y < 0.005; y += 0.00053) {
        const Vec3 p(x, y, 0);
        const Index c = loc.locate(p);
        ASSERT_NE(c, kInvalidIndex);
        const Vec3 exact = u0 + g * p;
        EXPECT_NEAR((taylor.at(p, c) - exact).norm(), 0.0, 1e-13) << "tri " << tri;
        host_err = std::max(host_err, (host.at(p, c) - exact).norm());
      }
    EXPECT_GT(host_err, 1e-4);  // the zeroth-order baseline is not exact
  }
}

TEST(MomentumExchange, ThirdLawWhenTheFluidDoesNotChange) {
  // Particles in a 4 x 2 channel, arbitrary impulses J* and c~; if the fluid velocity after
  // the "solve" equals the linearisation velocity, the fluid receives exactly -sum s J*.
  const mesh::Mesh m = mesh::make_channel_2d({0.004, 0.002, 4, 2});
  const mesh::PointLocator loc(m);
  SolidFraction sf(m, loc, DepositionParams{});
  std::vector<Vec3> x{Vec3(0.0005, 0.0005, 0), Vec3(0.001, 0.001, 0), Vec3(0.0031, 0.0014, 0)};
  std::vector<Real> r{150e-6, 250e-6, 200e-6};
  std::vector<Index> host(3, kInvalidIndex);
  sf.deposit(x, r, host);
  std::vector<Vec3> j{Vec3(1e-6, 2e-7, 0), Vec3(-3e-7, 1e-6, 0), Vec3(5e-7, -4e-7, 0)};
  std::vector<Real> c{1e-5, 2e-5, 3e-6}, s(3);
  for (int p = 0; p < 3; ++p) s[p] = depth_factor(r[p], 2);
  const fluid::VectorField u = linear_field(m, Mat3::Identity(), Vec3(0.1, 0, 0));
  MomentumExchange ex(m);
  const Real dt = 1e-3;
  ex.build_source(sf, j, c, s, u, dt);
  ex.record_fluid_impulse(u, dt);
  Vec3 expect = Vec3::Zero();
  for (int p = 0; p < 3; ++p) expect -= s[p] * j[p];
  EXPECT_NEAR((ex.balance().fluid_step - expect).norm(), 0.0, 1e-15 * expect.norm() + 1e-25);
  // The particles then receive other impulses: the difference is owed, the sum balances.
  std::vector<Vec3> j2{Vec3(2e-6, 0, 0), Vec3(0, 0, 0), Vec3(1e-7, 1e-7, 0)};
  ex.settle(sf, j2, s);
  EXPECT_LT(ex.balance().relative_error(), 1e-14);
  Vec3 owed = Vec3::Zero();
  for (int p = 0; p < 3; ++p) owed += -s[p] * j2[p] + s[p] * j[p];
  EXPECT_NEAR((ex.balance().owed - owed).norm(), 0.0, 1e-14 * owed.norm());
  // Next step: the owed impulse is paid through the explicit source.
  ex.build_source(sf, j2, c, s, u, dt);
  ex.record_fluid_impulse(u, dt);
  Vec3 paid = owed;
  for (int p = 0; p < 3; ++p) paid -= s[p] * j2[p];
  EXPECT_NEAR((ex.balance().fluid_step - paid).norm(), 0.0, 1e-14 * paid.norm());
}

}  // namespace
}  // namespace frazil::coupling
