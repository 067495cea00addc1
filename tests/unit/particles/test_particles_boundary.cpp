// Boundary interactions by plane kind: escape (removed and counted), stick (captured, frozen,
// acts as a fixed obstacle), sieve (passes below the cut diameter, blocks above); bad input
// (particles behind a wall reported; initial overlaps relaxed and counted).
#include <gtest/gtest.h>

#include <algorithm>

#include "particles/analytic_fluid.hpp"
#include "particles/particle_system.hpp"

namespace fp = frazil::particles;
using frazil::Real;
using frazil::Vec3;

namespace {
fp::AnalyticFluid vacuum() {
  fp::AnalyticFluidParams p;
  p.density = 0;
  p.viscosity = 0;
  return fp::AnalyticFluid(p);
}
fp::ParticleSystemConfig dry() {
  fp::ParticleSystemConfig c;
  c.gravity.setZero();
  c.drag = fp::DragLaw::none;
  c.dim = 2;
  return c;
}
fp::Plane plane_x(Real x, Real nx, fp::PlaneInteraction kind, Real cut = 0) {
  fp::Plane p;
  p.point = Vec3(x, 0, 0);
  p.normal = Vec3(nx, 0, 0);
  p.interaction = kind;
  p.cut_diameter = cut;
  return p;
}
}  // namespace

TEST(Boundary, EscapeRemovesAndCounts) {
  fp::ParticleSystem sys(dry());
  sys.planes().push_back(plane_x(1e-3, -1, fp::PlaneInteraction::escape));
  sys.store().add_with_density(Vec3(0.9e-3, 0, 0), Vec3(0.2, 0, 0), 2e-4, 917);
  sys.store().add_with_density(Vec3(0.0, 1e-3, 0), Vec3(0.0, 0, 0), 2e-4, 917);
  const auto fluid = vacuum();
  const auto rep = sys.step(fluid, 1e-3);
  EXPECT_EQ(rep.escaped, 1);
  EXPECT_EQ(sys.total_escaped(), 1);
  ASSERT_EQ(sys.store().size(), 1);
  EXPECT_EQ(sys.store().id()[0], 1);
}

TEST(Boundary, StickCapturesAndFrozenParticleIsAnObstacle) {
  fp::ParticleSystem sys(dry());
  sys.planes().push_back(plane_x(1e-3, -1, fp::PlaneInteraction::stick));
  const Real r = 2e-4;
  sys.store().add_with_density(Vec3(1e-3 - r - 20e-6, 0, 0), Vec3(0.1, 0.05, 0), r, 917);
  const auto fluid = vacuum();
  auto rep = sys.step(fluid, 1e-3);
  EXPECT_EQ(rep.captured, 1);
  EXPECT_EQ(sys.store().state()[0], fp::ParticleState::captured);
  const Vec3 frozen = sys.store().position()[0];
  // A second particle thrown at the captured one stops against it; the captured one stays.
  sys.store().add_with_density(frozen - Vec3(2 * r + 30e-6, 0, 0), Vec3(0.2, 0, 0), r, 917);
  for (int k = 0; k < 3; ++k) rep = sys.step(fluid, 1e-3);
  EXPECT_EQ((sys.store().position()[0] - frozen).norm(), 0.0);
  EXPECT_LE(2 * r - (sys.store().position()[1] - frozen).norm(), rep.tolerance);
  EXPECT_NEAR(sys.store().velocity()[1].x(), 0, 1e-3 * 0.2);
}

TEST(Boundary, SieveLetsSmallParticlesThrough) {
  fp::ParticleSystem sys(dry());
  sys.planes().push_back(plane_x(1e-3, -1, fp::PlaneInteraction::sieve, 350e-6));
  sys.store().add_with_density(Vec3(0.7e-3, 0, 0), Vec3(0.2, 0, 0), 150e-6, 917);     // d = 300 um
  sys.store().add_with_density(Vec3(0.7e-3, 1e-3, 0), Vec3(0.2, 0, 0), 200e-6, 917);  // 400 um
  const auto fluid = vacuum();
  for (int k = 0; k < 5; ++k) sys.step(fluid, 1e-3);
  EXPECT_GT(sys.store().position()[0].x(), 1.5e-3);                // passed
  EXPECT_LE(sys.store().position()[1].x(), 1e-3 - 200e-6 + 1e-9);  // held by the filter
}

TEST(BadInput, ParticleBehindWallIsReported) {
  fp::ParticleSystem sys(dry());
  fp::Plane floor;
  floor.normal = Vec3::UnitY();
  sys.planes().push_back(floor);
  sys.store().add_with_density(Vec3(0, 1e-3, 0), Vec3::Zero(), 2e-4, 917);
  sys.store().add_with_density(Vec3(1e-3, -5e-4, 0), Vec3::Zero(), 2e-4, 917);
  EXPECT_EQ(sys.inspect_input().outside_domain, 1);
  const auto rep = sys.step(vacuum(), 1e-3);
  EXPECT_EQ(rep.outside_domain, 1);
  EXPECT_EQ(sys.store().position()[1].y(), -5e-4);  // not dragged through the wall
}

TEST(BadInput, InitialOverlapsAreRelaxedAndCounted) {
  fp::ParticleSystem sys(dry());
  const Real r = 2e-4;
  // Three particles in a row, each pair overlapping by 30 % of r.
  for (int k = 0; k < 3; ++k)
    sys.store().add_with_density(Vec3(k * 1.7 * r, 0, 0), Vec3::Zero(), r, 917);
  const auto check = sys.inspect_input();
  EXPECT_EQ(check.overlapping_pairs, 2);
  EXPECT_NEAR(check.max_overlap, 0.3 * r, 1e-12);
  const auto fluid = vacuum();
  auto rep = sys.step(fluid, 1e-3);
  EXPECT_EQ(rep.initial_overlaps, 2);
  Real overlap = rep.max_initial_overlap;
  for (int k = 0; k < 40; ++k) {
    rep = sys.step(fluid, 1e-3);
    EXPECT_LE(rep.max_initial_overlap, overlap + 1e-12);  // monotone recovery, no blow-up
    overlap = rep.max_initial_overlap;
    for (const Vec3& v : sys.store().velocity()) EXPECT_LT(v.norm(), 0.3 * 0.3 * r / 1e-3);
  }
  EXPECT_EQ(rep.initial_overlaps, 0);
  EXPECT_EQ(sys.inspect_input().overlapping_pairs, 0);
}

namespace {
// A general boundary (as the coupling will provide from mesh faces): one square face of side
// 2 mm in the plane y = 0, closest point clamped to the face.
class SquareFace final : public fp::BoundaryFaces {
 public:
  void find_contacts(std::span<const Vec3> x, std::span<const Real> radius, Real delta,
                     std::vector<fp::BoundaryContact>& out) const override {
    for (std::size_t p = 0; p < x.size(); ++p) {
      const Vec3 c(std::clamp(x[p].x(), -1e-3, 1e-3), 0, 0);
      const Vec3 d = x[p] - c;
      const Real gap = d.norm() - radius[p];
      if (gap >= delta || d.y() <= 0) continue;
      fp::BoundaryContact b;
      b.particle = static_cast<frazil::Index>(p);
      b.face = 7;
      b.normal = d / d.norm();
      b.gap = gap;
      out.push_back(b);
    }
  }
};
}  // namespace

TEST(Boundary, GeneralFacesActAsObstacles) {
  fp::ParticleSystem sys(dry());
  const SquareFace face;
  sys.set_boundary_faces(&face);
  const Real r = 2e-4;
  // One particle falls on the face, one passes beside its edge.
  sys.store().add_with_density(Vec3(0, r + 50e-6, 0), Vec3(0, -0.2, 0), r, 917);
  sys.store().add_with_density(Vec3(2e-3, r + 50e-6, 0), Vec3(0, -0.2, 0), r, 917);
  const auto fluid = vacuum();
  fp::StepReport rep;
  for (int k = 0; k < 4; ++k) rep = sys.step(fluid, 1e-3);
  EXPECT_GE(sys.store().position()[0].y(), r - rep.tolerance);
  EXPECT_NEAR(sys.store().velocity()[0].y(), 0, 2 * rep.tolerance / 1e-3);
  EXPECT_LT(sys.store().position()[1].y(), 0);  // missed the face
  ASSERT_EQ(sys.contact_network().size(), 1);
  EXPECT_EQ(sys.contact_network().face[0], 7);
}
