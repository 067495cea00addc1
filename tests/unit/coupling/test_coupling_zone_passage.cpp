// Particles crossing a face zone (coupling/zone_passage.hpp): counted by the segment of their
// move over a step against the zone's faces, downstream and back, with their ice mass. The
// expected counts come from the moves chosen here; the mass from (1 - eps) rho_ice times the
// particle measure written out; by size class, each crossing downstream in the class of its
// radius (the last class closed, radii outside not counted).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "coupling/zone_passage.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/generate.hpp"

namespace frazil::coupling {
namespace {

constexpr Real kIce = 917.0, kEps = 0.5, kPi = 3.14159265358979323846;

// Upstream is the -x side of a filter across x: the owner is upstream where S_f points to +x.
ZonePassage passage_across_x(const mesh::Mesh& m, const std::string& zone_name) {
  for (const mesh::FaceZone& z : m.face_zones()) {
    if (z.name != zone_name) continue;
    std::vector<int> sign;
    for (const Index f : z.faces) sign.push_back(m.face_area_vector(f).x() > 0 ? 1 : -1);
    return ZonePassage(m, z.faces, sign, kIce);
  }
  throw std::runtime_error("no zone " + zone_name);
}

TEST(ZonePassage, CountsCrossingsEachWayWithTheirIceIn2D) {
  const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 10, 5, 1.0, false, 0.05});
  ZonePassage passage = passage_across_x(m, "filter");
  particles::ParticleStore store;
  const Index a = store.add(Vec3(0.049, 0.010, 0), Vec3::Zero(), 2e-4, 1e-8, kEps);
  const Index b = store.add(Vec3(0.0502, 0.020, 0), Vec3::Zero(), 1e-4, 1e-8, kEps);
  const Index c = store.add(Vec3(0.030, 0.005, 0), Vec3::Zero(), 1e-4, 1e-8, kEps);
  passage.remember(store);
  store.position()[a] = Vec3(0.0501, 0.011, 0);                    // downstream
  store.position()[b] = Vec3(0.0499, 0.019, 0);                    // back upstream
  store.position()[c] = Vec3(0.040, 0.005, 0);                     // upstream all along
  store.add(Vec3(0.06, 0.01, 0), Vec3::Zero(), 1e-4, 1e-8, kEps);  // injected in the step
  passage.count(store);
  const ZonePassageTotals& t = passage.totals();
  EXPECT_EQ(t.passed, 1);
  EXPECT_EQ(t.returned, 1);
  EXPECT_DOUBLE_EQ(t.passed_mass, (1 - kEps) * kIce * kPi * 2e-4 * 2e-4);
  EXPECT_DOUBLE_EQ(t.returned_mass, (1 - kEps) * kIce * kPi * 1e-4 * 1e-4);

  // The next step: a stays downstream, b crosses again; the totals add up.
  passage.remember(store);
  store.position()[a] = Vec3(0.052, 0.011, 0);
  store.position()[b] = Vec3(0.0505, 0.019, 0);
  passage.count(store);
  EXPECT_EQ(passage.totals().passed, 2);
  EXPECT_EQ(passage.totals().returned, 1);
}

TEST(ZonePassage, CountsAMoveThroughTheDiskOnceWhereverItCrossesIn3D) {
  const Real d = 0.025, l = 0.03, xf = 0.015;
  const mesh::Mesh m = mesh_gmsh::make_gmsh_pipe_3d({d, l, 4e-3, xf});
  ZonePassage passage = passage_across_x(m, "filter");
  // Through the axis, near the wall, and exactly through a vertex of the disk's triangles
  // (shared by several faces, counted once); one move parallel to the disk.
  const mesh::FaceZone* zone = nullptr;
  for (const mesh::FaceZone& z : m.face_zones())
    if (z.name == "filter") zone = &z;
  ASSERT_NE(zone, nullptr);
  Vec3 vertex = Vec3::Zero();
  for (const Index f : zone->faces) {
    for (const Index p : m.face_points(f)) {
      const Vec3& x = m.points()[p];
      const Real r = std::hypot(x.y(), x.z());
      if (r > 0.2 * d && r < 0.4 * d) vertex = x;  // an interior vertex of the disk
    }
  }
  ASSERT_NE(vertex.norm(), 0.0);
  particles::ParticleStore store;
  const Vec3 starts[] = {Vec3(xf - 1e-4, 0, 0), Vec3(xf - 1e-4, 0.0, 0.45 * d),
                         Vec3(xf - 1e-4, vertex.y(), vertex.z()), Vec3(xf - 5e-4, 0.001, 0)};
  for (const Vec3& x : starts) store.add(x, Vec3::Zero(), 1e-4, 1e-8, kEps);
  passage.remember(store);
  store.position()[0] = Vec3(xf + 1e-4, 0.0003, 0);
  store.position()[1] = Vec3(xf + 1e-4, 0.0, 0.45 * d);
  store.position()[2] = Vec3(xf + 1e-4, vertex.y(), vertex.z());
  store.position()[3] = Vec3(xf - 5e-4, 0.004, 0.002);
  passage.count(store);
  EXPECT_EQ(passage.totals().passed, 3);
  EXPECT_EQ(passage.totals().returned, 0);
  EXPECT_DOUBLE_EQ(passage.totals().passed_mass, 3 * (1 - kEps) * kIce * 4.0 / 3.0 * kPi * 1e-12);
}

TEST(ZonePassage, CountsTheCrossingsDownstreamBySizeClass) {
  const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 10, 5, 1.0, false, 0.05});
  const mesh::FaceZone& z = *m.find_zone("filter");
  std::vector<int> sign;
  for (const Index f : z.faces) sign.push_back(m.face_area_vector(f).x() > 0 ? 1 : -1);
  ZonePassage passage(m, z.faces, sign, kIce, {1e-4, 2e-4, 3e-4});
  ASSERT_EQ(passage.totals().passed_by_class.size(), 2u);
  // Radii 1e-4 (first class), 2e-4 (its lower edge: the second), 3e-4 (the last edge: the
  // second, closed), 4e-4 (outside), all crossing downstream; 1.5e-4 crossing back upstream.
  particles::ParticleStore store;
  const Real radii[] = {1e-4, 2e-4, 3e-4, 4e-4};
  for (int k = 0; k < 4; ++k)
    store.add(Vec3(0.049, 0.002 + 0.005 * k, 0), Vec3::Zero(), radii[k], 1e-8, kEps);
  const Index back = store.add(Vec3(0.0505, 0.022, 0), Vec3::Zero(), 1.5e-4, 1e-8, kEps);
  passage.remember(store);
  for (int k = 0; k < 4; ++k) store.position()[k].x() = 0.051;
  store.position()[back].x() = 0.0495;
  passage.count(store);
  const ZonePassageTotals& t = passage.totals();
  EXPECT_EQ(t.passed, 4);
  EXPECT_EQ(t.returned, 1);
  EXPECT_EQ(t.passed_by_class, (std::vector<std::int64_t>{1, 2}));
  const auto mass = [](Real r) { return (1 - kEps) * kIce * kPi * r * r; };
  EXPECT_DOUBLE_EQ(t.passed_mass_by_class[0], mass(1e-4));
  EXPECT_DOUBLE_EQ(t.passed_mass_by_class[1], mass(2e-4) + mass(3e-4));
  EXPECT_DOUBLE_EQ(t.passed_mass, mass(1e-4) + mass(2e-4) + mass(3e-4) + mass(4e-4));

  // Restored totals must have one value per class.
  ZonePassageTotals wrong = t;
  wrong.passed_by_class.pop_back();
  EXPECT_THROW(passage.restore(wrong), InputError);
  EXPECT_THROW(ZonePassage(m, z.faces, sign, kIce, {1e-4}), InputError);
  EXPECT_THROW(ZonePassage(m, z.faces, sign, kIce, {2e-4, 1e-4}), InputError);
}

TEST(ZonePassage, RefusesAZoneWithoutFacesOrSides) {
  const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 10, 5, 1.0, false, 0.05});
  EXPECT_THROW(ZonePassage(m, {}, {}, kIce), InputError);
  EXPECT_THROW(ZonePassage(m, {0, 1}, {1}, kIce), InputError);
}

}  // namespace
}  // namespace frazil::coupling
