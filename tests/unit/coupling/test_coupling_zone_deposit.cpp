// The deposit of a face zone (coupling/zone_deposit.hpp), on deposits built by hand (a particle
// store and a contact-force network filled directly):
//   - the paper's channel: the same deposit, count, solid and fuel fraction and force as
//     analyse_deposit (deposit_monitor.hpp), and its thickness as the largest face thickness;
//   - one row of particles touching a flat zone: 2 r on each covered face, 0 elsewhere, the
//     area-weighted mean and the covered area share on a graded channel, and the same numbers
//     with the zone seen from the other side (upstream at +x);
//   - a box zone of hexahedra and the filter disk of a Gmsh pipe: the covered fraction is the
//     area share of the faces holding the particles' feet (found here by barycentric tests);
//   - a chain of contacts to a particle on the zone is all in the deposit, a particle touching
//     a wall only and a contact without force are not; mass sum (1 - eps) rho_ice V;
//   - the cell pressures p = a x across the zone give a (x_up - x_down) of the cell centroids;
//   - a staircase zone: each face's upstream normal and cells from the zone's two sides;
//   - contacts with the zone's mesh faces (not planes) seed the deposit and carry the force.
#include "coupling/zone_deposit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "coupling/deposit_monitor.hpp"
#include "mesh/point_locator.hpp"
#include "mesh_gmsh/generate.hpp"

namespace frazil::coupling {
namespace {

using particles::contact::ContactForceNetwork;
constexpr Real kPiRef = std::numbers::pi;
constexpr Real kIce = 917.0;
constexpr Index kBottom = 0, kTop = 1, kFilter = 2;  // plane indices of the paper's case

// A hand-built deposit: particles, their active contacts, host cells and cell fields.
struct Scene {
  particles::ParticleStore store;
  ParticleIdMap ids;
  ContactForceNetwork net;
  std::vector<Index> host;

  Index add(const Vec3& x, Real r, Real eps = 0.5) {
    return store.add(x, Vec3::Zero(), r, particles::sphere_volume(r) * 900, eps);
  }
  void plane_contact(Index p, Index plane, const Vec3& n, Real force) {
    push(p, kInvalidIndex, plane, kInvalidIndex, n, force);
  }
  void face_contact(Index p, Index face, const Vec3& n, Real force) {
    push(p, kInvalidIndex, kInvalidIndex, face, n, force);
  }
  void pair_contact(Index a, Index b, Real force) {
    const Vec3 e = (store.position()[b] - store.position()[a]).normalized();
    push(a, b, kInvalidIndex, kInvalidIndex, e, force);
  }
  void finish(const mesh::Mesh& m) {
    ids.sync(store);
    const mesh::PointLocator loc(m);
    host.clear();
    for (const Vec3& x : store.position()) host.push_back(loc.locate(x));
  }

 private:
  void push(Index a, Index b, Index plane, Index face, const Vec3& n, Real force) {
    net.id_i.push_back(store.id()[a]);
    net.id_j.push_back(b == kInvalidIndex ? kInvalidIndex : store.id()[b]);
    net.plane.push_back(plane);
    net.face.push_back(face);
    net.force.push_back(force);
    net.normal.push_back(n);
    net.point_a.push_back(store.position()[a]);
    net.point_b.push_back(b == kInvalidIndex ? store.position()[a] : store.position()[b]);
  }
};

std::vector<Real> cell_field(const mesh::Mesh& m, auto f) {
  std::vector<Real> v(static_cast<std::size_t>(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c) v[c] = f(m.cell_centroid(c));
  return v;
}

Real zone_area(const mesh::Mesh& m, const mesh::FaceZone& z) {
  Real a = 0;
  for (const Index f : z.faces) a += m.face_area(f);
  return a;
}

// Edge f's y-range in a 2D channel.
std::pair<Real, Real> y_range(const mesh::Mesh& m, Index f) {
  const auto p = m.face_points(f);
  const Real a = m.points()[p[0]].y(), b = m.points()[p[1]].y();
  return {std::min(a, b), std::max(a, b)};
}

TEST(ZoneDeposit, ThePapersChannelGivesWhatAnalyseDepositGives) {
  const Real L = 0.02, H = 0.01, xf = 0.01;
  const mesh::Mesh m = mesh::make_channel_2d({L, H, 20, 10, 1.0, false, xf});
  const mesh::FaceZone& z = *m.find_zone("filter");
  Scene s;
  // A first layer on the filter, a second one on it, a bed particle on the bottom joined to
  // the layer, a free particle, a particle on the bottom wall alone, one joined by no force.
  std::vector<Index> layer;
  Real y = 2.2e-4;
  for (int k = 0; k < 12; ++k) {
    const Real r = 1.5e-4 + 1e-5 * (k % 5);
    layer.push_back(s.add(Vec3(xf - r, y, 0), r, 0.5));
    y += 2 * r + 3e-4;
  }
  std::vector<Index> second;
  for (std::size_t k = 0; k + 1 < layer.size(); k += 2) {
    const Vec3 xa = s.store.position()[layer[k]];
    second.push_back(s.add(xa - Vec3(4.3e-4, -1e-4, 0), 2e-4, 0.5));
  }
  const Index bed = s.add(Vec3(xf - 1.6e-3, 2e-4, 0), 2e-4, 0.5);
  const Index free_p = s.add(Vec3(0.004, 0.005, 0), 2e-4, 0.5);
  const Index wall_only = s.add(Vec3(0.003, 1.8e-4, 0), 1.8e-4, 0.5);
  const Index no_force = s.add(Vec3(xf - 1.2e-3, 0.008, 0), 1.7e-4, 0.5);
  for (std::size_t k = 0; k < layer.size(); ++k)
    s.plane_contact(layer[k], kFilter, Vec3(-1, 0, 0), 1e-4 * (k + 1));
  for (std::size_t k = 0; k < second.size(); ++k) s.pair_contact(second[k], layer[2 * k], 2e-5);
  s.pair_contact(bed, second[0], 3e-5);
  s.plane_contact(bed, kBottom, Vec3(0, 1, 0), 5e-5);
  s.plane_contact(wall_only, kBottom, Vec3(0, 1, 0), 4e-5);
  s.plane_contact(layer.back(), kTop, Vec3(0, -1, 0), 1e-5);
  s.pair_contact(no_force, second.back(), 0.0);
  s.finish(m);
  const auto alpha = cell_field(m, [](const Vec3& x) { return 0.3 + 0.5 * std::sin(x.y() * 400); });
  const auto p = cell_field(m, [](const Vec3& x) { return 1e4 * x.x() * x.x(); });
  const std::vector<Vec3> drag(static_cast<std::size_t>(s.store.size()), Vec3::Zero());

  const DepositStats ref =
      analyse_deposit(m, s.store, s.ids, s.net, kFilter, xf, s.host, alpha, drag, 1e-3);
  const ZoneDeposit zd(m, z, {{kFilter}, {}}, Vec3(0, H / 2, 0));
  const ZoneDepositStats st = zd.measure(s.store, s.ids, s.net, s.host, alpha, p, 1e-3);

  EXPECT_EQ(st.captured, ref.captured);
  EXPECT_EQ(st.captured, static_cast<Index>(layer.size() + second.size() + 1));
  EXPECT_EQ(st.in_deposit, ref.in_deposit);
  EXPECT_FALSE(st.in_deposit[free_p]);
  EXPECT_FALSE(st.in_deposit[wall_only]);
  EXPECT_FALSE(st.in_deposit[no_force]);
  EXPECT_EQ(st.solid_fraction, ref.mean_alpha);
  EXPECT_EQ(st.fuel_fraction, ref.fuel_fraction);
  EXPECT_EQ(st.zone_force, ref.filter_force);
  EXPECT_NEAR(st.thickness_max, ref.thickness, 1e-15);
  EXPECT_GT(ref.thickness, 1.7e-3);  // the bed particle sets it
}

// One particle of radius r_k touching the zone in each of the faces `covered` of a channel;
// upstream on the -x side (sign = 1) or on the +x side (sign = -1).
struct Row {
  std::vector<Index> covered;
  std::vector<Real> radius;
};

ZoneDepositStats row_on_channel(const mesh::Mesh& m, const Row& row, Real xf, int sign) {
  const mesh::FaceZone& z = *m.find_zone("filter");
  Scene s;
  for (std::size_t k = 0; k < row.covered.size(); ++k) {
    const auto [y0, y1] = y_range(m, z.faces[row.covered[k]]);
    const Real r = row.radius[k];
    const Index q = s.add(Vec3(xf - sign * r, 0.5 * (y0 + y1), 0), r, 0.4);
    s.plane_contact(q, 0, Vec3(-sign, 0, 0), 1e-4);
  }
  s.finish(m);
  const std::vector<Real> zeros(static_cast<std::size_t>(m.n_cells()), 0.0);
  const Vec3 upstream(sign > 0 ? 0.0 : 0.02, 0.005, 0);
  const ZoneDeposit zd(m, z, {{0}, {}}, upstream);
  return zd.measure(s.store, s.ids, s.net, s.host, zeros, zeros, 1e-3);
}

TEST(ZoneDeposit, ARowOfParticlesOnAFlatZoneAndItsMirror) {
  const Real xf = 0.01;
  const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 20, 10, 4.0, false, xf});  // graded
  const mesh::FaceZone& z = *m.find_zone("filter");
  const Row row{{0, 2, 3, 7, 9}, {1.5e-4, 1.75e-4, 2.05e-4, 2.25e-4, 2.5e-4}};
  Real area = 0, covered_area = 0, sum_2r_area = 0, mass = 0;
  for (std::size_t k = 0; k < z.faces.size(); ++k) {
    const auto [y0, y1] = y_range(m, z.faces[k]);
    area += y1 - y0;
  }
  std::vector<Real> expected(z.faces.size(), 0.0);
  for (std::size_t k = 0; k < row.covered.size(); ++k) {
    const auto [y0, y1] = y_range(m, z.faces[row.covered[k]]);
    const Real r = row.radius[k];
    expected[row.covered[k]] = 2 * r;
    covered_area += y1 - y0;
    sum_2r_area += 2 * r * (y1 - y0);
    mass += (1 - 0.4) * kIce * kPiRef * r * r;  // per unit depth: the disk area
  }
  for (const int sign : {1, -1}) {
    SCOPED_TRACE(sign > 0 ? "upstream at -x" : "upstream at +x");
    const ZoneDepositStats st = row_on_channel(m, row, xf, sign);
    EXPECT_EQ(st.captured, 5);
    ASSERT_EQ(st.face_thickness.size(), z.faces.size());
    for (std::size_t k = 0; k < z.faces.size(); ++k)
      EXPECT_NEAR(st.face_thickness[k], expected[k], 1e-17) << "face " << k;
    EXPECT_NEAR(st.thickness_max, 2 * 2.5e-4, 1e-17);
    EXPECT_NEAR(st.thickness_mean, sum_2r_area / area, 1e-17);
    EXPECT_NEAR(st.covered_fraction, covered_area / area, 1e-15);
    EXPECT_NEAR(st.captured_mass, mass, 1e-15 * mass);
    EXPECT_NEAR(st.zone_force,
                1e-4 * 0.75 * (1 / 1.5e-4 + 1 / 1.75e-4 + 1 / 2.05e-4 + 1 / 2.25e-4 + 1 / 2.5e-4),
                1e-12);
  }
  // Default radius bins: 10 equal bins from 1.5e-4 to 2.5e-4, each radius in its own bin:
  // (r - 1.5e-4) / 1e-5 = 0, 2.5, 5.5, 7.5, 10 (the largest in the last, closed bin).
  const ZoneDepositStats st = row_on_channel(m, row, xf, 1);
  ASSERT_EQ(st.radius_bin_edges.size(), 11u);
  EXPECT_DOUBLE_EQ(st.radius_bin_edges.front(), 1.5e-4);
  EXPECT_DOUBLE_EQ(st.radius_bin_edges.back(), 2.5e-4);
  EXPECT_EQ(st.radius_bin_counts, (std::vector<Index>{1, 0, 1, 0, 0, 1, 0, 1, 0, 1}));
}

TEST(ZoneDeposit, FixedRadiusBinsCountOnlyTheirRange) {
  const Real xf = 0.01;
  const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 20, 10, 1.0, false, xf});
  const mesh::FaceZone& z = *m.find_zone("filter");
  Scene s;
  const Real radii[] = {1e-4, 1.6e-4, 1.9e-4, 2.0e-4, 3e-4};
  for (int k = 0; k < 5; ++k) {
    const Index q = s.add(Vec3(xf - radii[k], 1e-3 * (2 * k + 1), 0), radii[k]);
    s.plane_contact(q, 0, Vec3(-1, 0, 0), 1e-4);
  }
  s.finish(m);
  const std::vector<Real> zeros(static_cast<std::size_t>(m.n_cells()), 0.0);
  ZoneDepositParams prm;
  prm.radius_bin_edges = {1.5e-4, 2e-4, 2.5e-4};
  const ZoneDeposit zd(m, z, {{0}, {}}, Vec3(0, 0.005, 0), prm);
  const ZoneDepositStats st = zd.measure(s.store, s.ids, s.net, s.host, zeros, zeros, 1e-3);
  EXPECT_EQ(st.radius_bin_edges, prm.radius_bin_edges);
  EXPECT_EQ(st.radius_bin_counts, (std::vector<Index>{2, 1}));  // 1e-4 and 3e-4 outside
  // The ice mass of each bin, as captured_mass weighs it (eps = 0.5, disks in 2D).
  const auto mass = [](Real r) { return 0.5 * kIce * kPiRef * r * r; };
  ASSERT_EQ(st.radius_bin_mass.size(), 2u);
  EXPECT_NEAR(st.radius_bin_mass[0], mass(1.6e-4) + mass(1.9e-4), 1e-18);
  EXPECT_NEAR(st.radius_bin_mass[1], mass(2.0e-4), 1e-18);
  prm.radius_bin_edges = {2e-4, 1e-4};
  EXPECT_THROW(ZoneDeposit(m, z, {{0}, {}}, Vec3(0, 0.005, 0), prm), InputError);
}

TEST(ZoneDeposit, ABoxZoneCoveredOnPart) {
  const Real xf = 0.5, r = 0.02;
  const mesh::Mesh m = mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 4, 4, 4, false, xf});
  const mesh::FaceZone& z = *m.find_zone("filter");
  ASSERT_EQ(z.faces.size(), 16u);
  Scene s;
  // Particles on 5 of the 16 squares (2 on one of them), radius r, touching the zone.
  const Real yz[][2] = {{0.1, 0.1}, {0.2, 0.15}, {0.6, 0.4}, {0.9, 0.9}, {0.35, 0.8}, {0.6, 0.9}};
  for (const auto& q : yz) {
    const Index p = s.add(Vec3(xf - r, q[0], q[1]), r, 0.5);
    s.plane_contact(p, 0, Vec3(-1, 0, 0), 2e-3);
  }
  s.finish(m);
  const std::vector<Real> zeros(static_cast<std::size_t>(m.n_cells()), 0.0);
  const ZoneDeposit zd(m, z, {{0}, {}}, Vec3(0, 0.5, 0.5));
  const ZoneDepositStats st = zd.measure(s.store, s.ids, s.net, s.host, zeros, zeros, 1e-3);
  EXPECT_DOUBLE_EQ(st.covered_fraction, 5.0 / 16);
  EXPECT_NEAR(st.thickness_mean, 5 * 2 * r / 16, 1e-15);
  EXPECT_NEAR(st.thickness_max, 2 * r, 1e-15);
  EXPECT_NEAR(st.captured_mass, 6 * 0.5 * kIce * 4.0 / 3 * kPiRef * r * r * r, 1e-15);
  EXPECT_NEAR(st.zone_force, 6 * 2e-3, 1e-15);  // 3D: no depth scaling
}

TEST(ZoneDeposit, TheFilterDiskOfAPipeCoveredOnPart) {
  mesh_gmsh::GmshPipeSpec spec;
  spec.diameter = 0.5;
  spec.length = 1.0;
  spec.cell_size = 0.1;
  spec.filter_x = 0.5;
  const mesh::Mesh m = mesh_gmsh::make_gmsh_pipe_3d(spec);
  const mesh::FaceZone& z = *m.find_zone("filter");
  const Real r = 0.004;
  Scene s;
  // Feet on the upper half of the disk at radius < 0.2.
  std::vector<Vec3> feet;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 6; ++j) {
      const Real rho = 0.02 + 0.03 * j, phi = kPiRef * (i + 0.5) / 12;
      feet.push_back(Vec3(0.5, rho * std::cos(phi), rho * std::sin(phi)));
    }
  for (const Vec3& f : feet) {
    const Index p = s.add(f - Vec3(r, 0, 0), r, 0.5);
    s.plane_contact(p, 0, Vec3(-1, 0, 0), 1e-3);
  }
  s.finish(m);
  // The triangles holding the feet, by barycentric coordinates in (y, z).
  const auto& P = m.points();
  std::set<std::size_t> holding;
  for (const Vec3& f : feet) {
    for (std::size_t k = 0; k < z.faces.size(); ++k) {
      const auto pts = m.face_points(z.faces[k]);
      const Eigen::Vector2d q(f.y(), f.z()), a(P[pts[0]].y(), P[pts[0]].z()),
          b(P[pts[1]].y(), P[pts[1]].z()), c(P[pts[2]].y(), P[pts[2]].z());
      Eigen::Matrix2d T;
      T.col(0) = b - a;
      T.col(1) = c - a;
      const Eigen::Vector2d l = T.inverse() * (q - a);
      if (l(0) > 1e-9 && l(1) > 1e-9 && l(0) + l(1) < 1 - 1e-9) holding.insert(k);
    }
  }
  ASSERT_GT(holding.size(), 10u);
  Real covered = 0;
  for (const std::size_t k : holding) covered += m.face_area(z.faces[k]);
  const std::vector<Real> zeros(static_cast<std::size_t>(m.n_cells()), 0.0);
  const ZoneDeposit zd(m, z, {{0}, {}}, Vec3(0, 0, 0));
  const ZoneDepositStats st = zd.measure(s.store, s.ids, s.net, s.host, zeros, zeros, 1e-3);
  EXPECT_EQ(st.captured, static_cast<Index>(feet.size()));
  EXPECT_NEAR(st.covered_fraction, covered / zone_area(m, z), 1e-14);
  for (const std::size_t k : holding) EXPECT_NEAR(st.face_thickness[k], 2 * r, 1e-14);
  EXPECT_NEAR(st.thickness_mean, 2 * r * covered / zone_area(m, z), 1e-14);
}

TEST(ZoneDeposit, AChainToTheZoneIsTheDepositAndAWallParticleIsNot) {
  const Real xf = 0.01, r = 2e-4;
  const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 20, 10, 1.0, false, xf});
  const mesh::FaceZone& z = *m.find_zone("filter");
  Scene s;
  const Index a = s.add(Vec3(xf - r, 0.005, 0), r, 0.3);
  const Index b = s.add(Vec3(xf - 3 * r, 0.005, 0), r, 0.3);
  const Index c = s.add(Vec3(xf - 5 * r, 0.005, 0), 1.5 * r, 0.3);
  const Index d = s.add(Vec3(0.004, r, 0), r, 0.3);           // on the bottom wall
  const Index e = s.add(Vec3(0.004, 3 * r, 0), r, 0.3);       // on d
  const Index f = s.add(Vec3(xf - 8 * r, 0.005, 0), r, 0.3);  // on c, no force
  s.plane_contact(a, kFilter, Vec3(-1, 0, 0), 1e-4);
  s.pair_contact(a, b, 1e-4);
  s.pair_contact(c, b, 1e-4);
  s.plane_contact(d, kBottom, Vec3(0, 1, 0), 1e-4);
  s.pair_contact(d, e, 1e-4);
  s.pair_contact(f, c, 0.0);
  s.finish(m);
  const std::vector<Real> zeros(static_cast<std::size_t>(m.n_cells()), 0.0);
  const ZoneDeposit zd(m, z, {{kFilter}, {}}, Vec3(0, 0.005, 0));
  const ZoneDepositStats st = zd.measure(s.store, s.ids, s.net, s.host, zeros, zeros, 1e-3);
  EXPECT_EQ(st.in_deposit, (std::vector<char>{1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(st.captured, 3);
  const Real mass = 0.7 * kIce * kPiRef * (r * r + r * r + 2.25 * r * r);
  EXPECT_NEAR(st.captured_mass, mass, 1e-15 * mass);
  // All three particles are assigned to the zone face at y = 0.005 +- 0.0005 (an edge between
  // two faces: either one): thickness = xf - (x_c - 1.5 r) = 6.5 r.
  EXPECT_NEAR(st.thickness_max, 6.5 * r, 1e-15);
}

TEST(ZoneDeposit, ALinearPressureGivesTheCentroidDifference) {
  const Real a = -250.0;
  for (const bool triangles : {false, true}) {
    SCOPED_TRACE(triangles ? "triangles" : "quads");
    const Real xf = 0.01;
    const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 20, 10, 2.0, triangles, xf});
    const mesh::FaceZone& z = *m.find_zone("filter");
    Scene s;
    s.finish(m);
    const auto p = cell_field(m, [&](const Vec3& x) { return a * x.x(); });
    const std::vector<Real> zeros(static_cast<std::size_t>(m.n_cells()), 0.0);
    const ZoneDeposit zd(m, z, {{kFilter}, {}}, Vec3(0, 0.005, 0));
    const ZoneDepositStats st = zd.measure(s.store, s.ids, s.net, s.host, zeros, p, 1e-3);
    Real sum = 0, area = 0;
    for (const Index f : z.faces) {
      Real xo = m.cell_centroid(m.owner(f)).x(), xn = m.cell_centroid(m.neighbour(f)).x();
      if (xo > xn) std::swap(xo, xn);  // upstream: the cell at x < xf
      sum += a * (xo - xn) * m.face_area(f);
      area += m.face_area(f);
    }
    EXPECT_NEAR(st.pressure_difference, sum / area, 1e-13);
    if (!triangles) {
      EXPECT_NEAR(st.pressure_difference, -a * 1e-3, 1e-13);  // h = 1 mm
    }
    EXPECT_EQ(st.captured, 0);
    EXPECT_EQ(st.thickness_max, 0.0);
    EXPECT_EQ(st.fuel_fraction, 1.0);
    EXPECT_TRUE(st.radius_bin_counts.empty());
  }
}

TEST(ZoneDeposit, AStaircaseZoneIsOrientedFaceByFace) {
  const Index nx = 10, ny = 5;
  const Real h = 0.1;
  const mesh::Mesh m = mesh::make_channel_2d({nx * h, ny * h, nx, ny});
  auto upstream = [&](Index c) {
    const Vec3& x = m.cell_centroid(c);
    return std::floor(x.x() / h) < 2 + std::floor(x.y() / h);
  };
  mesh::FaceZone z{"screen", "filter", {}};
  for (Index f = 0; f < m.n_internal_faces(); ++f)
    if (upstream(m.owner(f)) != upstream(m.neighbour(f))) z.faces.push_back(f);
  // The inlet's centre: a test against the faces' planes would put it below the upper steps.
  const ZoneDeposit zd(m, z, {}, Vec3(0, 0.25, 0));
  for (std::size_t k = 0; k < z.faces.size(); ++k) {
    const Index f = z.faces[k];
    const Index up = upstream(m.owner(f)) ? m.owner(f) : m.neighbour(f);
    const Index down = up == m.owner(f) ? m.neighbour(f) : m.owner(f);
    const Vec3 n = (m.cell_centroid(up) - m.cell_centroid(down)) / h;
    EXPECT_EQ(zd.upstream_cells()[k], up);
    EXPECT_EQ(zd.downstream_cells()[k], down);
    EXPECT_NEAR((zd.upstream_normals()[k] - n).norm(), 0, 1e-12) << "face " << f;
  }
  // Outside the mesh the point's side of each face plane decides: -x for the vertical faces.
  const mesh::Mesh c = mesh::make_channel_2d({0.02, 0.01, 20, 10, 1.0, false, 0.01});
  const ZoneDeposit outside(c, *c.find_zone("filter"), {}, Vec3(-1, 0.005, 0));
  for (const Vec3& n : outside.upstream_normals()) EXPECT_EQ(n, Vec3(-1, 0, 0));
}

TEST(ZoneDeposit, ContactsWithTheZonesMeshFaces) {
  const Real xf = 0.01, r = 2e-4;
  const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 20, 10, 1.0, false, xf});
  const mesh::FaceZone& z = *m.find_zone("filter");
  Scene s;
  const Index a = s.add(Vec3(xf - r, 0.0025, 0), r, 0.5);  // on zone face 2 (y in [2, 3] mm)
  const Index b = s.add(Vec3(xf - 3 * r, 0.0025, 0), r, 0.5);
  const Index w = s.add(Vec3(0.004, r, 0), r, 0.5);  // on a bottom face
  const Real theta = 0.3;
  s.face_contact(a, z.faces[2], Vec3(-std::cos(theta), std::sin(theta), 0), 1e-4);
  s.pair_contact(a, b, 5e-5);
  const Index bottom_face = m.find_patch("bottom")->start + 4;
  s.face_contact(w, bottom_face, Vec3(0, 1, 0), 1e-4);
  s.finish(m);
  const std::vector<Real> zeros(static_cast<std::size_t>(m.n_cells()), 0.0);
  const ZoneDeposit zd(m, z, {{}, z.faces}, Vec3(0, 0.005, 0));
  const ZoneDepositStats st = zd.measure(s.store, s.ids, s.net, s.host, zeros, zeros, 1e-3);
  EXPECT_EQ(st.in_deposit, (std::vector<char>{1, 1, 0}));
  EXPECT_NEAR(st.zone_force, 1e-4 * std::cos(theta) * 3 / (4 * r), 1e-15);
  EXPECT_NEAR(st.face_thickness[2], 4 * r, 1e-15);
  EXPECT_THROW(ZoneDeposit(m, z, {{}, {bottom_face}}, Vec3(0, 0.005, 0)), InputError);
  const mesh::FaceZone on_the_wall{"wall", "filter", {bottom_face}};
  EXPECT_THROW(ZoneDeposit(m, on_the_wall, {}, Vec3(0, 0.005, 0)), InputError);
}

}  // namespace
}  // namespace frazil::coupling
