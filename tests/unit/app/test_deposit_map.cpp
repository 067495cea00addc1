// The deposit thickness map of a filter zone (app/runners/deposit_map_output.hpp) and its figure
// (render/deposit_map_figures.hpp), on deposits built by hand:
//   - a 2D channel's filter with stacks of two particles on its lower half: 4 r on each of those
//     faces, 0 on the upper half, in the .vtp read back; the map's area-weighted mean is the
//     monitor's thickness_mean, and the profile figure is drawn;
//   - a 3D box's filter with particles on some of its squares: the same for polygons, drawn as a
//     map seen along the zone's normal;
//   - a restart keeps the entries up to its time and numbers the next file after them.
#include "app/runners/deposit_map_output.hpp"

#include <gtest/gtest.h>

#include "coupling/particle_id_map.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtk_reader.hpp"
#include "mesh/point_locator.hpp"
#include "particles/particle_store.hpp"
#include "render/deposit_map_figures.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using particles::contact::ContactForceNetwork;

struct Scene {
  particles::ParticleStore store;
  coupling::ParticleIdMap ids;
  ContactForceNetwork net;
  std::vector<Index> host;

  Index add(const Vec3& x, Real r) {
    return store.add(x, Vec3::Zero(), r, particles::sphere_volume(r) * 900, 0.5);
  }
  void plane_contact(Index p, Index plane, const Vec3& n) { push(p, kInvalidIndex, plane, n); }
  void pair_contact(Index a, Index b) {
    push(a, b, kInvalidIndex, (store.position()[b] - store.position()[a]).normalized());
  }
  coupling::ZoneDepositStats measure(const mesh::Mesh& m, const coupling::ZoneDeposit& zd) {
    ids.sync(store);
    const mesh::PointLocator loc(m);
    host.clear();
    for (const Vec3& x : store.position()) host.push_back(loc.locate(x));
    const std::vector<Real> zeros(static_cast<std::size_t>(m.n_cells()), 0.0);
    return zd.measure(store, ids, net, host, zeros, zeros, 1e-3);
  }

 private:
  void push(Index a, Index b, Index plane, const Vec3& n) {
    net.id_i.push_back(store.id()[a]);
    net.id_j.push_back(b == kInvalidIndex ? kInvalidIndex : store.id()[b]);
    net.plane.push_back(plane);
    net.face.push_back(kInvalidIndex);
    net.force.push_back(1e-4);
    net.normal.push_back(n);
    net.point_a.push_back(store.position()[a]);
    net.point_b.push_back(b == kInvalidIndex ? store.position()[a] : store.position()[b]);
  }
};

class DepositMap : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("frazil_deposit_map_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(DepositMap, StacksOnTheLowerHalfOfA2DFilter) {
  const Real xf = 0.01, H = 0.01, r = 2e-4;
  const mesh::Mesh m = mesh::make_channel_2d({0.02, H, 20, 10, 1.0, false, xf});
  const mesh::FaceZone& z = *m.find_zone("filter");
  ASSERT_EQ(z.faces.size(), 10u);
  Scene s;
  // One stack of two particles at the middle of each lower face: the first on the filter.
  for (int k = 0; k < 5; ++k) {
    const Real y = (k + 0.5) * H / 10;
    const Index a = s.add(Vec3(xf - r, y, 0), r);
    const Index b = s.add(Vec3(xf - 3 * r, y, 0), r);
    s.plane_contact(a, 2, Vec3(-1, 0, 0));
    s.pair_contact(b, a);
  }
  const coupling::ZoneDeposit zd(m, z, {{2}, {}}, Vec3(0, H / 2, 0));
  const coupling::ZoneDepositStats st = s.measure(m, zd);
  ASSERT_EQ(st.captured, 10);
  EXPECT_NEAR(st.thickness_mean, 0.5 * 4 * r, 1e-15);

  DepositMapOutput out(dir_, "cake", m, zd);
  out.write(0.25, st.face_thickness);
  const std::vector<io::PvdEntry> entries = io::read_pvd(dir_ / "deposit_cake.pvd");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].time, 0.25);
  EXPECT_EQ(entries[0].file, dir_ / "deposits" / "cake_00000.vtp");
  const io::VtkDataSet map = io::read_vtk_xml(entries[0].file);
  ASSERT_EQ(map.lines.size(), 10u);
  EXPECT_EQ(map.polys.size(), 0u);
  const std::vector<double>& h = map.find_cell_array("deposit_thickness")->values;
  for (std::size_t c = 0; c < 10; ++c) {
    const auto pts = map.lines.points_of(c);
    const Real y = 0.5 * (map.points[pts[0]].y() + map.points[pts[1]].y());
    if (y < H / 2) {
      EXPECT_NEAR(h[c], 4 * r, 1e-15) << "face at y = " << y;
    } else {
      EXPECT_EQ(h[c], 0.0) << "face at y = " << y;
    }
  }
  EXPECT_DOUBLE_EQ(render::deposit_map_mean(map, "map"), st.thickness_mean);

  render::FigureOptions o;
  o.width_px = 400;
  const auto drawn = render::draw_deposit_maps(dir_, dir_ / "figures", o, "test");
  ASSERT_EQ(drawn.size(), 1u);
  EXPECT_EQ(drawn[0].name, "cake");
  EXPECT_DOUBLE_EQ(drawn[0].mean, st.thickness_mean);
  EXPECT_NEAR(drawn[0].max, 4 * r, 1e-15);
  EXPECT_GT(fs::file_size(dir_ / "figures" / "deposit_cake.png"), 1000u);
}

TEST_F(DepositMap, ParticlesOnSomeSquaresOfA3DFilter) {
  const Real xf = 0.5, r = 0.02;
  const mesh::Mesh m = mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 4, 4, 4, false, xf});
  const mesh::FaceZone& z = *m.find_zone("filter");
  ASSERT_EQ(z.faces.size(), 16u);
  Scene s;
  // Particles on the squares of y < 0.5 only, one stack of three at (0.1, 0.1).
  const Real yz[][2] = {{0.1, 0.1}, {0.2, 0.6}, {0.4, 0.9}, {0.3, 0.35}};
  for (const auto& q : yz) s.plane_contact(s.add(Vec3(xf - r, q[0], q[1]), r), 0, Vec3(-1, 0, 0));
  const Index b = s.add(Vec3(xf - 3 * r, 0.1, 0.1), r), c = s.add(Vec3(xf - 5 * r, 0.1, 0.1), r);
  s.pair_contact(b, 0);
  s.pair_contact(c, b);
  const coupling::ZoneDeposit zd(m, z, {{0}, {}}, Vec3(0, 0.5, 0.5));
  const coupling::ZoneDepositStats st = s.measure(m, zd);
  ASSERT_EQ(st.captured, 6);

  DepositMapOutput out(dir_, "cake", m, zd);
  out.write(1.0, st.face_thickness);
  const io::VtkDataSet map = io::read_vtk_xml(dir_ / "deposits" / "cake_00000.vtp");
  ASSERT_EQ(map.polys.size(), 16u);
  const std::vector<double>& h = map.find_cell_array("deposit_thickness")->values;
  const std::vector<double>& area = map.find_cell_array("area")->values;
  int covered = 0;
  for (std::size_t k = 0; k < 16; ++k) {
    Vec3 centre = Vec3::Zero();
    const auto pts = map.polys.points_of(k);
    for (const auto p : pts) centre += map.points[p] / static_cast<double>(pts.size());
    EXPECT_NEAR(centre.x(), xf, 1e-15);
    EXPECT_NEAR(area[k], 1.0 / 16, 1e-15);
    if (centre.y() > 0.5) {
      EXPECT_EQ(h[k], 0.0) << "square at " << centre.transpose();
    }
    if (h[k] > 0) ++covered;
    if (centre.y() < 0.25 && centre.z() < 0.25) {
      EXPECT_NEAR(h[k], 6 * r, 1e-15);
    }
  }
  EXPECT_EQ(covered, 4);
  EXPECT_DOUBLE_EQ(render::deposit_map_mean(map, "map"), st.thickness_mean);
  EXPECT_NEAR(st.thickness_mean, (6 * r + 3 * 2 * r) / 16, 1e-15);

  render::FigureOptions o;
  o.width_px = 400;
  const auto drawn = render::draw_deposit_maps(dir_, dir_, o, "");
  ASSERT_EQ(drawn.size(), 1u);
  EXPECT_GT(fs::file_size(dir_ / "deposit_cake.png"), 1000u);
}

TEST_F(DepositMap, ARestartKeepsTheEntriesUpToItsTime) {
  const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 20, 10, 1.0, false, 0.01});
  const coupling::ZoneDeposit zd(m, *m.find_zone("filter"), {{2}, {}}, Vec3(0, 0.005, 0));
  const std::vector<Real> h(10, 1e-4);
  {
    DepositMapOutput out(dir_, "cake", m, zd);
    for (int k = 1; k <= 4; ++k) out.write(0.1 * k, h);
  }
  DepositMapOutput again(dir_, "cake", m, zd);
  again.resume(0.2, 0.1);
  again.write(0.3, h);
  const std::vector<io::PvdEntry> entries = io::read_pvd(dir_ / "deposit_cake.pvd");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[1].time, 0.1 * 2);
  EXPECT_EQ(entries[2].time, 0.3);
  EXPECT_EQ(entries[2].file, dir_ / "deposits" / "cake_00002.vtp");
}

}  // namespace
}  // namespace frazil::app
