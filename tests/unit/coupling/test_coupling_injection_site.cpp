// InjectionSite (injection_site.hpp): positions uniform by area over a patch, the inward offset
// r + U(0, depth), nothing within r of the patch's rim, the distance to the patch; and the
// axis-aligned slab, which must repeat the original slab injector's formula bit for bit.
//
// Uniformity: the sample moments of the in-patch coordinates against the exact moments of the
// region a sample may reach (the patch shrunk by r from its rim), within 4 standard errors
// (each standard error the sample standard deviation of the averaged quantity over sqrt(n)).
// Tilted copies of the built-in channel and box (rotated, so that no normal or side lies along
// an axis) take the general path; the Gmsh pipe's inlet is a disk meshed with triangles.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "coupling/injection_site.hpp"
#include "coupling/random.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/generate.hpp"

namespace frazil::coupling {
namespace {

// The mesh with every point moved by `map` (a rotation keeps the faces' orientation).
mesh::Mesh transformed(const mesh::Mesh& m, const std::function<Vec3(const Vec3&)>& map) {
  std::vector<Vec3> points;
  for (const Vec3& p : m.points()) points.push_back(map(p));
  std::vector<std::vector<Index>> faces;
  std::vector<Index> owner, neighbour;
  for (Index f = 0; f < m.n_faces(); ++f) {
    const auto fp = m.face_points(f);
    faces.emplace_back(fp.begin(), fp.end());
    owner.push_back(m.owner(f));
    if (!m.is_boundary_face(f)) neighbour.push_back(m.neighbour(f));
  }
  return mesh::Mesh::from_topology(m.dim(), std::move(points), std::move(faces), std::move(owner),
                                   std::move(neighbour), m.patches(), m.face_zones());
}

// Running first and second moments of a few quantities, with their standard errors.
struct Moments {
  std::vector<Real> sum, sum2;
  Real n = 0;
  explicit Moments(std::size_t k) : sum(k, 0), sum2(k, 0) {}
  void add(const std::vector<Real>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      sum[i] += v[i];
      sum2[i] += v[i] * v[i];
    }
    n += 1;
  }
  Real mean(std::size_t i) const { return sum[i] / n; }
  Real standard_error(std::size_t i) const {
    const Real var = sum2[i] / n - mean(i) * mean(i);
    return std::sqrt(std::max(var, Real(0)) / n);
  }
};

#define EXPECT_MOMENT(m, i, exact)                                      \
  EXPECT_NEAR((m).mean(i), (exact), 4 * (m).standard_error(i) + 1e-300) \
      << "quantity " << (i) << ", " << (m).n << " samples"

// Exact moments of a uniform density over [a, b]: E x, E x^2.
Real mean_of(Real a, Real b) {
  return 0.5 * (a + b);
}
Real second_moment_of(Real a, Real b) {
  return (a * a + a * b + b * b) / 3;
}

TEST(InjectionSite, UnknownOrEmptyPatchIsAnErrorNamingIt) {
  const mesh::Mesh m = mesh::make_channel_2d({0.02, 0.01, 4, 2});
  try {
    InjectionSite site(m, "nozzle");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'nozzle'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inlet"), std::string::npos) << e.what();
  }
  std::vector<mesh::Patch> patches = m.patches();
  ASSERT_EQ(patches.back().name, "top");
  // A patch without faces: "top" emptied into "bottom"'s range is not possible, so a patch of
  // size 0 is appended after the last one.
  patches.push_back(
      {"empty", mesh::PatchKind::inlet, mesh::ParticleInteraction::escape, m.n_faces(), 0});
  std::vector<Vec3> points = m.points();
  std::vector<std::vector<Index>> faces;
  std::vector<Index> owner, neighbour;
  for (Index f = 0; f < m.n_faces(); ++f) {
    const auto fp = m.face_points(f);
    faces.emplace_back(fp.begin(), fp.end());
    owner.push_back(m.owner(f));
    if (!m.is_boundary_face(f)) neighbour.push_back(m.neighbour(f));
  }
  const mesh::Mesh with_empty =
      mesh::Mesh::from_topology(2, points, faces, owner, neighbour, patches, m.face_zones());
  try {
    InjectionSite site(with_empty, "empty");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'empty' has no faces"), std::string::npos) << e.what();
  }
}

// The channel's inlet at x = 0 and its outlet at x = L are slabs; the original injector's formula
// (x0 + r + U(0, depth), then U(lo + r, hi - r)) is repeated draw for draw.
TEST(InjectionSite, AxisAlignedSegmentRepeatsTheSlabFormulaBitForBit) {
  const Real length = 0.1, height = 0.025, depth = 1e-3;
  const mesh::Mesh m = mesh::make_channel_2d({length, height, 100, 25});
  const InjectionSite inlet(m, "inlet");
  ASSERT_TRUE(inlet.is_axis_aligned_slab());
  EXPECT_DOUBLE_EQ(inlet.slab_width(), height);
  Random a(20140401), b(20140401), radii(7);
  for (int k = 0; k < 5000; ++k) {
    const Real r = radii.uniform(150e-6, 250e-6);
    const std::optional<Vec3> got = inlet.sample(r, depth, a);
    ASSERT_TRUE(got.has_value());
    Vec3 want = Vec3::Zero();
    const Real x0 = 0;
    const Vec3 cross_lo(0, 0, 0), cross_hi(0, height, 0);
    want[0] = x0 + r + b.uniform(0, depth);
    for (int i = 1; i < 2; ++i) want[i] = b.uniform(cross_lo[i] + r, cross_hi[i] - r);
    ASSERT_EQ(got->x(), want.x()) << "sample " << k;
    ASSERT_EQ(got->y(), want.y()) << "sample " << k;
    ASSERT_EQ(got->z(), 0.0);
  }
  // The outlet: inward is -x, so x in [L - r - depth, L - r].
  const InjectionSite outlet(m, "outlet");
  ASSERT_TRUE(outlet.is_axis_aligned_slab());
  Random c(5);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 x = *outlet.sample(200e-6, depth, c);
    EXPECT_LE(x.x(), length - 200e-6);
    EXPECT_GE(x.x(), length - 200e-6 - depth);
    EXPECT_GE(x.y(), 200e-6);
    EXPECT_LE(x.y(), height - 200e-6);
  }
}

TEST(InjectionSite, AxisAlignedRectangleRepeatsTheSlabFormulaBitForBit) {
  const Vec3 lo(0.1, -0.02, 0.03), hi(0.15, 0.01, 0.07);
  const mesh::Mesh m = mesh::make_box_3d({lo, hi, 5, 3, 4});
  const InjectionSite inlet(m, "inlet");
  ASSERT_TRUE(inlet.is_axis_aligned_slab());
  EXPECT_DOUBLE_EQ(inlet.slab_width(), hi.y() - lo.y());
  Random a(11), b(11);
  const Real depth = 2e-3;
  for (int k = 0; k < 5000; ++k) {
    const Real r = 1e-4 + 1e-7 * k;
    const Vec3 got = *inlet.sample(r, depth, a);
    Vec3 want = Vec3::Zero();
    want[0] = lo.x() + r + b.uniform(0, depth);
    for (int i = 1; i < 3; ++i) want[i] = b.uniform(lo[i] + r, hi[i] - r);
    ASSERT_EQ(got.x(), want.x()) << "sample " << k;
    ASSERT_EQ(got.y(), want.y()) << "sample " << k;
    ASSERT_EQ(got.z(), want.z()) << "sample " << k;
  }
}

// A tilted channel: its inlet is a straight segment off the axes, sampled face by face.
TEST(InjectionSite, TiltedSegmentIsUniformAwayFromItsEnds) {
  const Real length = 0.02, height = 0.01, angle = 0.4;
  const Eigen::AngleAxisd rot(angle, Vec3::UnitZ());
  const Vec3 shift(0.3, -0.1, 0);
  // Grading: faces of unequal lengths, so a face must be chosen by its length.
  mesh::ChannelSpec spec{length, height, 4, 7};
  spec.grading_y = 3.0;
  const mesh::Mesh m = transformed(mesh::make_channel_2d(spec),
                                   [&](const Vec3& p) { return Vec3(rot * p + shift); });
  const InjectionSite site(m, "inlet");
  ASSERT_FALSE(site.is_axis_aligned_slab());
  EXPECT_NEAR(site.area(), height, 1e-15);
  const Vec3 origin = shift;                // the inlet's end at y = 0
  const Vec3 along = rot * Vec3::UnitY();   // along the inlet
  const Vec3 inward = rot * Vec3::UnitX();  // into the channel
  const Real r = 1e-3, depth = 2e-3;
  Random rng(3);
  Moments mo(4);
  const int n = 200000;
  int rejected = 0;
  for (int k = 0; k < n; ++k) {
    const std::optional<Vec3> x = site.sample(r, depth, rng);
    if (!x) {
      ++rejected;
      continue;
    }
    const Real s = (*x - origin).dot(along), h = (*x - origin).dot(inward);
    ASSERT_GE(s, r - 1e-15);
    ASSERT_LE(s, height - r + 1e-15);
    ASSERT_GE(h, r - 1e-15);
    ASSERT_LE(h, r + depth + 1e-15);
    ASSERT_NEAR(x->z(), 0.0, 0.0);
    mo.add({s, s * s, h, h * h});
  }
  // Points within r of either end are refused: a fraction 2 r / H (binomial, 4 sigma).
  const Real p = 2 * r / height;
  EXPECT_NEAR(rejected, n * p, 4 * std::sqrt(n * p * (1 - p)));
  EXPECT_MOMENT(mo, 0, mean_of(r, height - r));
  EXPECT_MOMENT(mo, 1, second_moment_of(r, height - r));
  EXPECT_MOMENT(mo, 2, mean_of(r, r + depth));
  EXPECT_MOMENT(mo, 3, second_moment_of(r, r + depth));
}

// A tilted box: its inlet a rectangle a x b off the axes, of quads (fans of 4 triangles) or of
// triangles (tetrahedra); the reachable region is the rectangle shrunk by r on each side.
void check_tilted_rectangle(bool tetrahedra) {
  const Vec3 lo(0, 0, 0), hi(0.02, 0.012, 0.008);
  mesh::BoxSpec spec{lo, hi, 3, 5, 4};
  spec.tetrahedra = tetrahedra;
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(0.5, Vec3::UnitZ()) * Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()))
          .toRotationMatrix();
  const Vec3 shift(-0.01, 0.2, 0.05);
  const mesh::Mesh m =
      transformed(mesh::make_box_3d(spec), [&](const Vec3& p) { return Vec3(rot * p + shift); });
  const InjectionSite site(m, "inlet");
  ASSERT_FALSE(site.is_axis_aligned_slab());
  const Real a = hi.y(), b = hi.z();
  EXPECT_NEAR(site.area(), a * b, 1e-15);
  const Vec3 ey = rot * Vec3::UnitY(), ez = rot * Vec3::UnitZ(), ex = rot * Vec3::UnitX();
  const Real r = 1e-3, depth = 1e-3;
  Random rng(17);
  Moments mo(7);
  const int n = 200000;
  int rejected = 0;
  for (int k = 0; k < n; ++k) {
    const std::optional<Vec3> x = site.sample(r, depth, rng);
    if (!x) {
      ++rejected;
      continue;
    }
    const Vec3 d = *x - shift;
    const Real u = d.dot(ey), v = d.dot(ez), h = d.dot(ex);
    ASSERT_GE(u, r - 1e-15);
    ASSERT_LE(u, a - r + 1e-15);
    ASSERT_GE(v, r - 1e-15);
    ASSERT_LE(v, b - r + 1e-15);
    ASSERT_GE(h, r - 1e-15);
    ASSERT_LE(h, r + depth + 1e-15);
    mo.add({u, u * u, v, v * v, u * v, h, h * h});
  }
  const Real p = 1 - (a - 2 * r) * (b - 2 * r) / (a * b);  // the border strip of width r
  EXPECT_NEAR(rejected, n * p, 4 * std::sqrt(n * p * (1 - p)));
  EXPECT_MOMENT(mo, 0, mean_of(r, a - r));
  EXPECT_MOMENT(mo, 1, second_moment_of(r, a - r));
  EXPECT_MOMENT(mo, 2, mean_of(r, b - r));
  EXPECT_MOMENT(mo, 3, second_moment_of(r, b - r));
  EXPECT_MOMENT(mo, 4, mean_of(r, a - r) * mean_of(r, b - r));  // independent
  EXPECT_MOMENT(mo, 5, mean_of(r, r + depth));
  EXPECT_MOMENT(mo, 6, second_moment_of(r, r + depth));
}

TEST(InjectionSite, TiltedRectangleOfQuadsIsUniformAwayFromItsSides) {
  check_tilted_rectangle(false);
}

TEST(InjectionSite, TiltedRectangleOfTrianglesIsUniformAwayFromItsSides) {
  check_tilted_rectangle(true);
}

// A convex polygon (counter-clockwise), its area and moments by Green's theorem.
using Polygon = std::vector<Eigen::Vector2d>;
struct PolygonMoments {
  Real area = 0, mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;  // integrals of 1, x, y, x^2, ...
};
PolygonMoments moments_of(const Polygon& p) {
  PolygonMoments m;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d& a = p[k];
    const Eigen::Vector2d& b = p[(k + 1) % p.size()];
    const Real c = a.x() * b.y() - b.x() * a.y();
    m.area += c / 2;
    m.mx += c * (a.x() + b.x()) / 6;
    m.my += c * (a.y() + b.y()) / 6;
    m.mxx += c * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) / 12;
    m.myy += c * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 12;
    m.mxy += c * (2 * a.x() * a.y() + a.x() * b.y() + b.x() * a.y() + 2 * b.x() * b.y()) / 24;
  }
  return m;
}
// The part of p where n . x >= c (Sutherland-Hodgman).
Polygon clip(const Polygon& p, const Eigen::Vector2d& n, Real c) {
  Polygon out;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d& a = p[k];
    const Eigen::Vector2d& b = p[(k + 1) % p.size()];
    const Real fa = n.dot(a) - c, fb = n.dot(b) - c;
    if (fa >= 0) out.push_back(a);
    if ((fa >= 0) != (fb >= 0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
  }
  return out;
}

// The Gmsh pipe's inlet: a disk meshed with triangles, its rim the inscribed polygon of its
// boundary edges. A sample may reach the polygon shrunk by r (each edge moved in by r).
TEST(InjectionSite, DiskOfTrianglesIsUniformAwayFromItsRim) {
  const Real diameter = 0.02;
  const mesh::Mesh m = mesh_gmsh::make_gmsh_pipe_3d({diameter, 0.02, 0.004});
  const InjectionSite site(m, "inlet");
  ASSERT_FALSE(site.is_axis_aligned_slab());
  // The rim, from the mesh: the edges used by one face of the patch, in the (y, z) plane.
  const mesh::Patch* inlet = m.find_patch("inlet");
  std::map<std::pair<Index, Index>, int> uses;
  Real area = 0;
  for (Index f = inlet->start; f < inlet->start + inlet->size; ++f) {
    area += m.face_area(f);
    const auto fp = m.face_points(f);
    for (std::size_t k = 0; k < fp.size(); ++k)
      ++uses[{std::min(fp[k], fp[(k + 1) % fp.size()]), std::max(fp[k], fp[(k + 1) % fp.size()])}];
  }
  EXPECT_NEAR(site.area(), area, 1e-12 * area);
  const Real r = 1e-3, depth = 1e-3;
  Polygon reach{
      {-diameter, -diameter}, {diameter, -diameter}, {diameter, diameter}, {-diameter, diameter}};
  int rim_edges = 0;
  for (const auto& [edge, n] : uses) {
    if (n != 1) continue;
    ++rim_edges;
    const Eigen::Vector2d a(m.points()[edge.first].y(), m.points()[edge.first].z());
    const Eigen::Vector2d b(m.points()[edge.second].y(), m.points()[edge.second].z());
    Eigen::Vector2d normal(-(b - a).y(), (b - a).x());  // towards the centre
    normal.normalize();
    if (normal.dot(-a) < 0) normal = -normal;
    reach = clip(reach, normal, normal.dot(a) + r);
  }
  ASSERT_GE(rim_edges, 12);
  const PolygonMoments pm = moments_of(reach);
  Random rng(23);
  Moments mo(7);
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const std::optional<Vec3> x = site.sample(r, depth, rng);
    if (!x) continue;
    ASSERT_GE(x->x(), r - 1e-12);
    ASSERT_LE(x->x(), r + depth + 1e-12);
    ASSERT_LE(std::hypot(x->y(), x->z()), diameter / 2 - r + 1e-12);
    mo.add({x->y(), x->y() * x->y(), x->z(), x->z() * x->z(), x->y() * x->z(), x->x(),
            x->x() * x->x()});
  }
  // Accepted: the reachable area over the patch's (to the polygon's rounding of 1e-12).
  EXPECT_NEAR(mo.n / n, pm.area / area, 4 * std::sqrt(pm.area / area * (1 - pm.area / area) / n));
  EXPECT_MOMENT(mo, 0, pm.mx / pm.area);
  EXPECT_MOMENT(mo, 1, pm.mxx / pm.area);
  EXPECT_MOMENT(mo, 2, pm.my / pm.area);
  EXPECT_MOMENT(mo, 3, pm.myy / pm.area);
  EXPECT_MOMENT(mo, 4, pm.mxy / pm.area);
  EXPECT_MOMENT(mo, 5, mean_of(r, r + depth));
  EXPECT_MOMENT(mo, 6, second_moment_of(r, r + depth));
}

TEST(InjectionSite, DistanceToThePatch) {
  // 2D: the inlet x = 0, y in [0, 0.01]: perpendicular above it, to the end points beyond.
  const mesh::Mesh m2 = mesh::make_channel_2d({0.02, 0.01, 4, 3});
  const InjectionSite s2(m2, "inlet");
  EXPECT_NEAR(s2.distance_to_patch(Vec3(0.003, 0.004, 0)), 0.003, 1e-15);
  EXPECT_NEAR(s2.distance_to_patch(Vec3(-0.002, 0.004, 0)), 0.002, 1e-15);
  EXPECT_NEAR(s2.distance_to_patch(Vec3(0.003, 0.014, 0)), 0.005, 1e-15);
  EXPECT_NEAR(s2.distance_to_patch(Vec3(0.003, -0.004, 0)), 0.005, 1e-15);
  EXPECT_TRUE(s2.near_patch(Vec3(0.003, 0.004, 0), 0.0031));
  EXPECT_FALSE(s2.near_patch(Vec3(0.003, 0.004, 0), 0.0029));
  EXPECT_FALSE(s2.near_patch(Vec3(0.003, 0.014, 0), 0.0049));  // inside the box's reach in x
  // 3D: the box inlet x = 0, (y, z) in [0, 0.01] x [0, 0.02], of tetrahedra's triangles: over
  // the face, beyond an edge, beyond a corner.
  mesh::BoxSpec spec{Vec3(0, 0, 0), Vec3(0.03, 0.01, 0.02), 3, 2, 3};
  spec.tetrahedra = true;
  const mesh::Mesh m3 = mesh::make_box_3d(spec);
  const InjectionSite s3(m3, "inlet");
  EXPECT_NEAR(s3.distance_to_patch(Vec3(0.004, 0.003, 0.007)), 0.004, 1e-15);
  EXPECT_NEAR(s3.distance_to_patch(Vec3(0.004, 0.013, 0.007)), 0.005, 1e-15);
  EXPECT_NEAR(s3.distance_to_patch(Vec3(0.0, -0.003, 0.024)), 0.005, 1e-15);
  EXPECT_NEAR(s3.distance_to_patch(Vec3(0.012, 0.013, 0.024)), 0.013, 1e-15);
}

}  // namespace
}  // namespace frazil::coupling
