// Particles against mesh faces (coupling/mesh_boundary_faces.hpp), against closed-form
// geometry: a box corner gives three rows with the axis normals and exact gaps (hexahedra and
// tetrahedra); the pipe's curved wall gives the row of the facet under the particle (normal and
// gap from the facet's own plane, within the facet angle of the direction to the axis); a row
// per point on shared edges and vertices, none for a coplanar neighbour's edge, and one for the
// tip of a re-entrant corner; sieve faces block only d >= cut, zone faces from both sides;
// particles outside a wall get no rows and are counted; escape through outlet faces, also in a
// ParticleSystem step; particles falling on a meshed floor settle without overlap.
#include <gtest/gtest.h>

#include <limits>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "coupling/mesh_boundary_faces.hpp"
#include "mesh/cell_builder.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/generate.hpp"
#include "particles/analytic_fluid.hpp"
#include "particles/particle_system.hpp"

namespace frazil::coupling {
namespace {

using particles::BoundaryContact;
using particles::ParticleState;
using particles::PlaneInteraction;

std::vector<Index> patch_faces(const mesh::Mesh& m, const std::string& name) {
  const mesh::Patch* p = m.find_patch(name);
  EXPECT_NE(p, nullptr) << name;
  std::vector<Index> f;
  for (Index k = 0; k < p->size; ++k) f.push_back(p->start + k);
  return f;
}

// Every boundary face of the mesh, blocking.
MeshBoundaryFaces all_walls(const mesh::Mesh& m) {
  std::vector<BoundaryFaceSet> sets;
  for (const mesh::Patch& p : m.patches()) sets.push_back({patch_faces(m, p.name)});
  return MeshBoundaryFaces(m, sets);
}

std::vector<BoundaryContact> contacts(const MeshBoundaryFaces& faces, const Vec3& x, Real r,
                                      Real delta) {
  std::vector<BoundaryContact> out;
  const Vec3 xs[1] = {x};
  const Real rs[1] = {r};
  faces.find_contacts(xs, rs, delta, out);
  return out;
}

const BoundaryContact* with_normal(const std::vector<BoundaryContact>& rows, const Vec3& n) {
  for (const BoundaryContact& b : rows)
    if ((b.normal - n).norm() < 1e-12) return &b;
  return nullptr;
}

mesh::Mesh unit_box(bool tetrahedra) {
  return mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 2, 2, 2, tetrahedra});
}

TEST(MeshBoundaryFaces, BoxCornerGivesThreeAxisRows) {
  // Hexahedra: centre (0.1, 0.12, 0.15), r = 0.05: gaps 0.05, 0.07, 0.10 to x = 0, y = 0,
  // z = 0; the next faces of each wall lie >= 0.35 away in its plane, beyond r + delta.
  {
    const mesh::Mesh m = unit_box(false);
    const auto rows = contacts(all_walls(m), Vec3(0.1, 0.12, 0.15), 0.05, 0.12);
    ASSERT_EQ(rows.size(), 3u);
    const Real gap[3] = {0.05, 0.07, 0.10};
    for (int a = 0; a < 3; ++a) {
      const BoundaryContact* b = with_normal(rows, Vec3::Unit(a));
      ASSERT_NE(b, nullptr) << "axis " << a;
      EXPECT_NEAR(b->gap, gap[a], 1e-15);
      EXPECT_TRUE(m.is_boundary_face(b->face));
      EXPECT_NEAR(std::abs(m.face_centroid(b->face)[a]), 0, 1e-15);
      EXPECT_EQ(b->plane, kInvalidIndex);
      EXPECT_EQ(b->particle, 0);
    }
  }
  // Tetrahedra: each square is two triangles. On the main diagonal the centre lies over the
  // diagonal through the corner (Kuhn split) or well inside one triangle (the other split):
  // either way one row per wall.
  {
    const mesh::Mesh m = unit_box(true);
    const auto rows = contacts(all_walls(m), Vec3(0.1, 0.1, 0.1), 0.06, 0.1);
    ASSERT_EQ(rows.size(), 3u);
    for (int a = 0; a < 3; ++a) {
      const BoundaryContact* b = with_normal(rows, Vec3::Unit(a));
      ASSERT_NE(b, nullptr) << "axis " << a;
      EXPECT_NEAR(b->gap, 0.04, 1e-15);
    }
  }
}

TEST(MeshBoundaryFaces, RowsAtSharedEdgesAndVertices) {
  // Channel floor: faces [i dx, (i+1) dx] x {0}, dx = 0.1.
  const mesh::Mesh ch = mesh::make_channel_2d({1.0, 0.5, 10, 5});
  const MeshBoundaryFaces floor(ch, std::vector<BoundaryFaceSet>{{patch_faces(ch, "bottom")}});
  const Real r = 0.02, g = 0.005, delta = 0.02;
  // Over the shared vertex x = 0.3: both faces' closest point, one row.
  auto rows = contacts(floor, Vec3(0.3, r + g, 0), r, delta);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR((rows[0].normal - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(rows[0].gap, g, 1e-15);
  // Just beside it, over the face [0.3, 0.4]: the other face's end (0.3, 0) lies in the same
  // line, so its row (at sqrt((r+g)^2 + 0.01^2) - r < delta) is implied and left out.
  rows = contacts(floor, Vec3(0.31, r + g, 0), r, delta);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR((rows[0].normal - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(rows[0].gap, g, 1e-15);
  EXPECT_GT(ch.face_centroid(rows[0].face).x(), 0.3);

  // Box walls (hexahedra, faces 0.5 x 0.5): over the edge y = 0.5 of the wall x = 0, over
  // the vertex (y, z) = (0.5, 0.5), and beside the edge.
  const mesh::Mesh box = unit_box(false);
  const MeshBoundaryFaces walls(box, std::vector<BoundaryFaceSet>{{patch_faces(box, "inlet")}});
  for (const Vec3& x : {Vec3(0.03, 0.5, 0.3), Vec3(0.03, 0.5, 0.5), Vec3(0.03, 0.51, 0.49)}) {
    rows = contacts(walls, x, 0.02, 0.02);
    ASSERT_EQ(rows.size(), 1u) << x.transpose();
    EXPECT_NEAR((rows[0].normal - Vec3(1, 0, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR(rows[0].gap, 0.01, 1e-15);
  }
  // Tetrahedra: over a triangle's diagonal.
  const mesh::Mesh tet = unit_box(true);
  const MeshBoundaryFaces tet_walls(tet, std::vector<BoundaryFaceSet>{{patch_faces(tet, "inlet")}});
  for (const Vec3& x : {Vec3(0.03, 0.2, 0.2), Vec3(0.03, 0.3, 0.2), Vec3(0.03, 0.75, 0.25)}) {
    rows = contacts(tet_walls, x, 0.02, 0.02);
    ASSERT_EQ(rows.size(), 1u) << x.transpose();
    EXPECT_NEAR((rows[0].normal - Vec3(1, 0, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR(rows[0].gap, 0.01, 1e-15);
  }
}

// L-shaped domain [0,2]x[0,1] u [0,1]x[1,2] of three unit squares, one patch "walls".
mesh::Mesh l_shape() {
  std::vector<Vec3> pts;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) pts.emplace_back(i, j, 0);
  pts.pop_back();  // (2, 2) is no corner of the L
  auto id = [](Index i, Index j) { return i + 3 * j; };
  mesh::CellList cells;
  cells.add(mesh::CellType::quad, {id(0, 0), id(1, 0), id(1, 1), id(0, 1)});
  cells.add(mesh::CellType::quad, {id(1, 0), id(2, 0), id(2, 1), id(1, 1)});
  cells.add(mesh::CellType::quad, {id(0, 1), id(1, 1), id(1, 2), id(0, 2)});
  return mesh::build_mesh_from_cells(
      2, std::move(pts), cells,
      {{"walls", mesh::PatchKind::wall, mesh::ParticleInteraction::block, 0, 0}},
      [](std::span<const Index>) { return Index{0}; });
}

TEST(MeshBoundaryFaces, ReentrantCornerAndOutside) {
  const mesh::Mesh m = l_shape();
  const MeshBoundaryFaces walls = all_walls(m);
  const Real r = 0.02, delta = 0.1;
  // Inside, facing the corner (1, 1) of the notch: the same vertex on both faces, one row
  // along the diagonal, gap sqrt(2) 0.05 - r.
  std::vector<BoundaryContact> rows;
  Index outside = -1;
  const Vec3 inside[1] = {Vec3(0.95, 0.95, 0)};
  const Real rs[1] = {r};
  walls.find_contacts(inside, rs, delta, rows, outside);
  EXPECT_EQ(outside, 0);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR((rows[0].normal - Vec3(-1, -1, 0).normalized()).norm(), 0, 1e-15);
  EXPECT_NEAR(rows[0].gap, std::sqrt(2.0) * 0.05 - r, 1e-15);
  // Over the notch's side x = 1 (y in [1, 2]) with the tip (1, 1) at 0.112: the face
  // y = 1, x in [1, 2] lies behind that side's line, so only the side's row.
  rows = contacts(walls, Vec3(0.9, 1.05, 0), r, delta);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR((rows[0].normal - Vec3(-1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(rows[0].gap, 0.1 - r, 1e-15);
  // In the notch (outside), and below the floor: no rows, counted.
  const Vec3 out[3] = {Vec3(1.05, 1.04, 0), Vec3(0.5, -0.01, 0), Vec3(0.5, 0.5, 0)};
  const Real r3[3] = {r, r, r};
  rows.clear();
  walls.find_contacts(out, r3, delta, rows, outside);
  EXPECT_EQ(outside, 2);
  EXPECT_TRUE(rows.empty());  // the third is far from every wall
}

TEST(MeshBoundaryFaces, SieveAndZoneFacesFromBothSides) {
  // Channel 0.1 x 0.025, 20 x 5 quads, filter at x = 0.05 (faces 5 mm high).
  const mesh::Mesh ch = mesh::make_channel_2d({0.1, 0.025, 20, 5, 1.0, false, 0.05});
  const mesh::FaceZone& zone = ch.face_zones().at(0);
  const Real xf = 0.05, cut = 300e-6, g = 1e-5, delta = 5e-5;
  const MeshBoundaryFaces sieve(
      ch, std::vector<BoundaryFaceSet>{{zone.faces, PlaneInteraction::sieve, cut}});
  const Real big = 200e-6, small = 100e-6, at_cut = 150e-6;
  const std::vector<Vec3> x = {Vec3(xf - big - g, 0.0123, 0), Vec3(xf - small - g, 0.0123, 0),
                               Vec3(xf + big + g, 0.0071, 0), Vec3(xf - at_cut - g, 0.0171, 0)};
  const std::vector<Real> r = {big, small, big, at_cut};
  std::vector<BoundaryContact> rows;
  sieve.find_contacts(x, r, delta, rows);
  ASSERT_EQ(rows.size(), 3u);  // the small one passes
  EXPECT_EQ(rows[0].particle, 0);
  EXPECT_EQ(rows[1].particle, 2);
  EXPECT_EQ(rows[2].particle, 3);
  EXPECT_NEAR((rows[0].normal - Vec3(-1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((rows[1].normal - Vec3(1, 0, 0)).norm(), 0, 1e-15);  // downstream side
  for (const BoundaryContact& b : rows) {
    EXPECT_NEAR(b.gap, g, 1e-15);
    EXPECT_EQ(b.interaction, PlaneInteraction::sieve);
    EXPECT_TRUE(std::binary_search(zone.faces.begin(), zone.faces.end(), b.face));
  }
  // Zone faces are internal: nothing is ever outside them.
  Index outside = -1;
  rows.clear();
  sieve.find_contacts(x, r, delta, rows, outside);
  EXPECT_EQ(outside, 0);
  // An escape face must be a boundary face.
  EXPECT_THROW(
      MeshBoundaryFaces(ch, std::vector<BoundaryFaceSet>{{zone.faces, PlaneInteraction::escape}}),
      InputError);
  EXPECT_THROW(MeshBoundaryFaces(ch, std::vector<BoundaryFaceSet>{{zone.faces}, {zone.faces}}),
               InputError);
}

TEST(MeshBoundaryFaces, AValveSieveShutsAndOpensByItsCutDiameter) {
  const mesh::Mesh ch = mesh::make_channel_2d({0.1, 0.025, 20, 5, 1.0, false, 0.05});
  const mesh::FaceZone& zone = ch.face_zones().at(0);
  const Real xf = 0.05, g = 1e-5, delta = 5e-5, r = 100e-6;
  MeshBoundaryFaces valve(ch,
                          std::vector<BoundaryFaceSet>{{zone.faces, PlaneInteraction::sieve, 0.0}});
  const std::vector<Vec3> x = {Vec3(xf - r - g, 0.0123, 0)};
  const std::vector<Real> rad = {r};
  std::vector<BoundaryContact> rows;
  valve.find_contacts(x, rad, delta, rows);
  EXPECT_EQ(rows.size(), 1u);  // shut: a cut of 0 stops every particle
  valve.set_cut_diameter(zone.faces, std::numeric_limits<Real>::infinity());
  rows.clear();
  valve.find_contacts(x, rad, delta, rows);
  EXPECT_TRUE(rows.empty());  // open: none
  valve.set_cut_diameter(zone.faces, 0.0);
  valve.find_contacts(x, rad, delta, rows);
  EXPECT_EQ(rows.size(), 1u);
  MeshBoundaryFaces walls(
      ch, std::vector<BoundaryFaceSet>{{{ch.n_internal_faces()}, PlaneInteraction::block}});
  EXPECT_THROW(walls.set_cut_diameter(std::vector<Index>{ch.n_internal_faces()}, 0.0), InputError);
  EXPECT_THROW(valve.set_cut_diameter(std::vector<Index>{0}, 0.0), InputError);
}

TEST(MeshBoundaryFaces, PipeWallRowIsTheFacetUnderTheParticle) {
  mesh_gmsh::GmshPipeSpec spec;
  spec.diameter = 1.0;
  spec.length = 1.0;
  spec.cell_size = 0.15;
  const mesh::Mesh m = mesh_gmsh::make_gmsh_pipe_3d(spec);
  const std::vector<Index> wall = patch_faces(m, "walls");
  const MeshBoundaryFaces walls(m, std::vector<BoundaryFaceSet>{{wall}});
  auto perp = [](const Vec3& v) { return Vec3(0, v.y(), v.z()); };
  auto angle = [](const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); };
  const Real r = 0.01, g = 0.002, delta = 0.01;
  int tested = 0;
  for (std::size_t k = 0; k < wall.size(); k += 7) {
    const Index f = wall[k];
    const auto fp = m.face_points(f);
    const Vec3 &a = m.points()[fp[0]], &b = m.points()[fp[1]], &c = m.points()[fp[2]];
    const Vec3 centroid = (a + b + c) / 3.0;
    if (centroid.x() < 0.2 || centroid.x() > 0.8) continue;  // away from the pipe's ends
    Vec3 n_out = (b - a).cross(c - a).normalized();
    if (n_out.dot(perp(centroid)) < 0) n_out = -n_out;
    // The centre at r + g straight in from the facet's centroid: its projection is the
    // centroid, so this facet's plane gives the gap.
    const Vec3 x = centroid - (r + g) * n_out;
    const auto rows = contacts(walls, x, r, delta);
    ASSERT_FALSE(rows.empty());
    const auto nearest = std::min_element(
        rows.begin(), rows.end(), [](const auto& p, const auto& q) { return p.gap < q.gap; });
    EXPECT_NEAR(nearest->gap, g, 1e-12);
    EXPECT_NEAR((nearest->normal + n_out).norm(), 0, 1e-12);
    // The facet angle: how far its normal is from the radial directions at its vertices; the
    // radial direction at x (a positive combination of those) lies within it.
    Real facet_angle = 0;
    for (const Vec3* v : {&a, &b, &c}) facet_angle = std::max(facet_angle, angle(n_out, perp(*v)));
    EXPECT_LE(angle(nearest->normal, -perp(x)), facet_angle + 1e-12);
    EXPECT_LT(facet_angle, 0.5);
    // Every row: its closest point x - (gap + r) n lies on its own wall facet, no nearer than
    // the nearest, and the normal points to the axis side.
    for (const BoundaryContact& row : rows) {
      EXPECT_TRUE(std::binary_search(wall.begin(), wall.end(), row.face));
      const Vec3 q = x - (row.gap + r) * row.normal;
      const auto rp = m.face_points(row.face);
      const Vec3 &ra = m.points()[rp[0]], &rb = m.points()[rp[1]], &rc = m.points()[rp[2]];
      const Vec3 nf = (rb - ra).cross(rc - ra);
      EXPECT_NEAR((q - ra).dot(nf.normalized()), 0, 1e-12);
      for (const auto& [p0, p1] : {std::pair{&ra, &rb}, {&rb, &rc}, {&rc, &ra}})
        EXPECT_GE((*p1 - *p0).cross(q - *p0).dot(nf), -1e-12);  // inside each edge
      EXPECT_GE(row.gap, g - 1e-12);
      EXPECT_GT(row.normal.dot(-perp(x)), 0);
    }
    ++tested;
  }
  EXPECT_GE(tested, 5);
}

TEST(MeshBoundaryFaces, EscapeThroughOutletFaces) {
  const Real L = 0.1, H = 0.025;
  const mesh::Mesh ch = mesh::make_channel_2d({L, H, 20, 5});
  const std::vector<BoundaryFaceSet> sets = {{patch_faces(ch, "inlet"), PlaneInteraction::escape},
                                             {patch_faces(ch, "outlet"), PlaneInteraction::escape},
                                             {patch_faces(ch, "bottom")},
                                             {patch_faces(ch, "top")}};
  const MeshBoundaryFaces faces(ch, sets);
  const Real r = 1e-4, e = 1e-5;
  const std::vector<Vec3> x = {Vec3(L + e, 0.0123, 0),  // beyond the outlet: escapes
                               Vec3(L - e, 0.0123, 0),  // inside
                               Vec3(L + e, 0.0123, 0),  // beyond, but captured: stays
                               Vec3(L + e, H + e, 0),   // beyond the outlet's top corner: escapes
                               Vec3(L - e, H - e, 0),   // inside the corner
                               Vec3(-e, 0.005, 0),     // beyond the inlet, at a face's end: escapes
                               Vec3(0.05, H + e, 0)};  // behind the top wall: not an exit
  const std::vector<Real> rad(x.size(), r);
  std::vector<ParticleState> st(x.size(), ParticleState::free);
  st[2] = ParticleState::captured;
  EXPECT_EQ(faces.mark_escaped(x, rad, st), 3);
  const std::vector<ParticleState> want = {ParticleState::escaped,  ParticleState::free,
                                           ParticleState::captured, ParticleState::escaped,
                                           ParticleState::free,     ParticleState::escaped,
                                           ParticleState::free};
  EXPECT_EQ(st, want);
  // Escape faces never block.
  std::vector<BoundaryContact> rows;
  const Vec3 near_outlet[1] = {Vec3(L - r - e, 0.0123, 0)};
  const Real r1[1] = {r};
  faces.find_contacts(near_outlet, r1, 1e-4, rows);
  EXPECT_TRUE(rows.empty());

  // In a particle step: a particle moving out through the outlet is removed and counted.
  particles::ParticleSystemConfig cfg;
  cfg.dim = 2;
  cfg.gravity.setZero();
  cfg.drag = particles::DragLaw::none;
  particles::ParticleSystem sys(cfg);
  sys.set_boundary_faces(&faces);
  sys.store().add_with_density(Vec3(L - 0.2 * r, 0.0123, 0), Vec3(0.05, 0, 0), r, 917);
  sys.store().add_with_density(Vec3(0.05, 0.0123, 0), Vec3(0.05, 0, 0), r, 917);
  particles::AnalyticFluidParams vacuum;
  vacuum.density = 0;
  vacuum.viscosity = 0;
  const particles::AnalyticFluid fluid(vacuum);
  const particles::StepReport rep = sys.step(fluid, 1e-3);  // moves 5e-5 = r / 2
  EXPECT_EQ(rep.escaped, 1);
  EXPECT_EQ(sys.total_escaped(), 1);
  ASSERT_EQ(sys.store().size(), 1);
  EXPECT_EQ(sys.store().id()[0], 1);
}

// Ice-like spheres in fuel, heavier than it, dropped in a 4 mm box held by its faces only.
void settle_in_box(bool tetrahedra) {
  const Real side = 4e-3;
  const mesh::Mesh box =
      mesh::make_box_3d({Vec3(0, 0, 0), Vec3(side, side, side), 4, 4, 4, tetrahedra});
  const MeshBoundaryFaces faces = all_walls(box);
  particles::ParticleSystemConfig cfg;  // 3D, gravity -9.81 e_y, Schiller-Naumann drag
  particles::ParticleSystem sys(cfg);
  sys.set_boundary_faces(&faces);
  const Real r = 2e-4;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<Real> jitter(-1e-4, 1e-4);
  // Two layers: 3 x 3 at y = 1.5 mm, and 2 x 2 over the gaps at y = 3 mm (the gaps between
  // four first-layer spheres, 2 sqrt(2) 0.5 mm - 2 r wide, let them through to the floor).
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      sys.store().add_with_density(
          Vec3(1e-3 * (i + 1) + jitter(rng), 1.5e-3, 1e-3 * (k + 1) + jitter(rng)), Vec3::Zero(), r,
          2500);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k)
      sys.store().add_with_density(Vec3(1e-3 * (i + 1.5), 3e-3, 1e-3 * (k + 1.5)), Vec3::Zero(), r,
                                   2500);
  particles::AnalyticFluidParams fuel;  // quiescent, 850 kg/m^3, 1e-3 Pa s
  const particles::AnalyticFluid fluid(fuel);
  particles::StepReport rep;
  const Real dt = 1e-3;
  for (int n = 0; n < 300; ++n) {
    rep = sys.step(fluid, dt);
    ASSERT_TRUE(rep.converged) << "step " << n;
    ASSERT_LE(rep.max_overlap, rep.tolerance) << "step " << n;
  }
  // At rest on the floor, inside every wall, no two overlapping: measured from the positions.
  const auto x = sys.store().position();
  const auto v = sys.store().velocity();
  ASSERT_EQ(x.size(), 13u);
  const Real tol = rep.tolerance;
  for (std::size_t p = 0; p < x.size(); ++p) {
    EXPECT_NEAR(x[p].y(), r, tol) << "particle " << p;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(x[p][a] - r, -tol);
      EXPECT_GE(side - x[p][a] - r, -tol);
    }
    EXPECT_LE(v[p].norm(), tol / dt);  // at rest, to the solver's resolution
    for (std::size_t q = p + 1; q < x.size(); ++q) EXPECT_GE((x[q] - x[p]).norm() - 2 * r, -tol);
  }
}

TEST(MeshBoundaryFaces, ParticlesSettleOnAMeshedFloorHexahedra) {
  settle_in_box(false);
}
TEST(MeshBoundaryFaces, ParticlesSettleOnAMeshedFloorTetrahedra) {
  settle_in_box(true);
}

}  // namespace
}  // namespace frazil::coupling
