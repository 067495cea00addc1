// Rules per patch and face zone → planes and faces (coupling/particle_boundaries.hpp,
// collapse_to_plane.hpp): the built-in channel gives the filter case's five planes in its order,
// with plane distances bit-identical to the planes written by hand; a 3D box and a pipe collapse
// their flat ends and filter disk and keep curved or folded walls as faces; a flat wall with
// the domain on both sides of its line, a zone that does not span the domain and a zone whose
// plane cuts a cell stay faces; every mistake in the rules is an InputError naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "coupling/collapse_to_plane.hpp"
#include "coupling/particle_boundaries.hpp"
#include "mesh/cell_builder.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/generate.hpp"

namespace frazil::coupling {
namespace {

using particles::Plane;
using particles::PlaneInteraction;

ParticleRule patch(const std::string& name, PlaneInteraction kind) {
  return {name, false, kind, 0, std::nullopt};
}
ParticleRule zone(const std::string& name, PlaneInteraction kind, std::optional<Vec3> side,
                  Real cut = 0) {
  return {name, true, kind, cut, side};
}

// The planes of the paper's channel as the filter case writes them by hand.
std::vector<Plane> hand_planes(Real L, Real H, Real filter_x) {
  auto plane = [](Vec3 point, Vec3 normal, PlaneInteraction kind, std::string name) {
    Plane p;
    p.point = point;
    p.normal = normal;
    p.interaction = kind;
    p.name = std::move(name);
    return p;
  };
  using PI = PlaneInteraction;
  return {plane(Vec3(0, 0, 0), Vec3(0, 1, 0), PI::block, "bottom"),
          plane(Vec3(0, H, 0), Vec3(0, -1, 0), PI::block, "top"),
          plane(Vec3(filter_x, 0, 0), Vec3(-1, 0, 0), PI::block, "filter"),
          plane(Vec3(0, 0, 0), Vec3(1, 0, 0), PI::escape, "inlet"),
          plane(Vec3(L, 0, 0), Vec3(-1, 0, 0), PI::escape, "outlet")};
}

std::vector<ParticleRule> channel_rules(Real H) {
  return {patch("inlet", PlaneInteraction::escape), patch("outlet", PlaneInteraction::escape),
          patch("bottom", PlaneInteraction::block), patch("top", PlaneInteraction::block),
          zone("filter", PlaneInteraction::block, Vec3(0, 0.5 * H, 0))};
}

TEST(ParticleBoundaries, ChannelGivesTheFilterCasePlanes) {
  const Real L = 0.1, H = 0.025;
  struct Grid {
    Index nx, ny;
    Real grading;
    bool triangles;
  };
  // The demo case's 100 x 25 quads (cases/filter2d), graded and triangle variants.
  for (const Grid grid : {Grid{100, 25, 1.0, false}, Grid{40, 10, 3.0, false},
                          Grid{40, 10, 1.0, true}, Grid{30, 7, 0.3, true}}) {
    const mesh::Mesh m =
        mesh::make_channel_2d({L, H, grid.nx, grid.ny, grid.grading, grid.triangles, 0.05});
    const ParticleBoundaries b = build_particle_boundaries(m, channel_rules(H));
    EXPECT_EQ(b.faces, nullptr);
    // The filter case takes the filter's x from its first face.
    const Real filter_x = m.face_centroid(m.face_zones()[0].faces[0]).x();
    EXPECT_NEAR(filter_x, 0.05, 1e-15);
    const std::vector<Plane> want = hand_planes(L, H, filter_x);
    ASSERT_EQ(b.planes.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(b.planes[k].name, want[k].name);
      EXPECT_EQ(b.planes[k].interaction, want[k].interaction);
      EXPECT_EQ(b.planes[k].normal, want[k].normal) << want[k].name;  // exactly
    }
    EXPECT_EQ(b.planes[0].point.y(), 0.0);
    EXPECT_EQ(b.planes[1].point.y(), H);
    EXPECT_EQ(b.planes[2].point.x(), filter_x);
    EXPECT_EQ(b.planes[3].point.x(), 0.0);
    EXPECT_EQ(b.planes[4].point.x(), L);
    // Bit-identical distances, in and around the domain.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<Real> ux(-0.2 * L, 1.2 * L), uy(-0.2 * H, 1.2 * H);
    for (int t = 0; t < 10000; ++t) {
      const Vec3 x(ux(rng), uy(rng), 0);
      for (std::size_t k = 0; k < want.size(); ++k)
        ASSERT_EQ(particles::plane_distance(b.planes[k], x), particles::plane_distance(want[k], x))
            << want[k].name << " at " << x.transpose();
    }
    // Parts in rule order: inlet, outlet, bottom, top, filter → planes 3, 4, 0, 1, 2.
    ASSERT_EQ(b.parts.size(), 5u);
    const Index plane_of_rule[5] = {3, 4, 0, 1, 2};
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(b.parts[i].name, channel_rules(H)[i].name);
      ASSERT_EQ(b.parts[i].planes.size(), 1u);
      EXPECT_EQ(b.parts[i].planes[0], plane_of_rule[i]);
      EXPECT_TRUE(b.parts[i].faces.empty());
    }
  }
}

TEST(ParticleBoundaries, WithoutCollapseEverythingIsFaces) {
  const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 20, 5, 1.0, false, 0.05});
  const ParticleBoundaries b = build_particle_boundaries(m, channel_rules(0.025), false);
  EXPECT_TRUE(b.planes.empty());
  ASSERT_NE(b.faces, nullptr);
  EXPECT_EQ(b.faces->n_faces(), m.n_boundary_faces() + 5);  // + the filter's 5 faces
  EXPECT_EQ(b.parts[4].faces, m.face_zones()[0].faces);
  const mesh::Patch& top = *m.find_patch("top");
  ASSERT_EQ(b.parts[3].faces.size(), static_cast<std::size_t>(top.size));
  EXPECT_EQ(b.parts[3].faces.front(), top.start);
  // A zone without a side point, or with it on the plane, stays faces too.
  auto rules = channel_rules(0.025);
  rules[4].particles_side.reset();
  EXPECT_EQ(build_particle_boundaries(m, rules).parts[4].faces.size(), 5u);
  rules[4].particles_side = Vec3(0.05, 0.3, 0);
  EXPECT_EQ(build_particle_boundaries(m, rules).parts[4].faces.size(), 5u);
}

// A by-pass valve's zone: a sieve whose cut the run switches, 0 while shut (every particle
// stops), infinite while open (none), whether the zone became a plane or stayed faces.
TEST(ParticleBoundaries, AValveZoneShutsAndOpensByItsCut) {
  const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 20, 5, 1.0, false, 0.05});
  const Real r = 1e-4, g = 1e-5, delta = 5e-5;
  const std::vector<Vec3> x = {Vec3(0.05 - r - g, 0.012, 0)};  // against the zone, upstream
  const std::vector<Real> rad = {r};
  const Real open = std::numeric_limits<Real>::infinity();
  auto rules = channel_rules(0.025);
  rules[4].interaction = PlaneInteraction::sieve;
  for (const bool collapse : {true, false}) {
    ParticleBoundaries b = build_particle_boundaries(m, rules, collapse);
    std::vector<Plane> planes = b.planes;
    auto blocked = [&] {  // rows of the zone for the particle: a plane or its faces
      for (const Index k : b.parts[4].planes)
        if (particles::plane_blocks(planes[k], 2 * r) &&
            particles::plane_distance(planes[k], x[0]) - r < delta)
          return true;
      if (!b.faces) return false;
      std::vector<particles::BoundaryContact> rows;
      b.faces->find_contacts(x, rad, delta, rows);
      return std::any_of(rows.begin(), rows.end(), [](const particles::BoundaryContact& c) {
        return c.interaction == PlaneInteraction::sieve;
      });
    };
    EXPECT_EQ(b.parts[4].planes.empty(), !collapse);
    EXPECT_TRUE(blocked()) << "shut, collapse " << collapse;
    set_sieve_cut_diameter(b, planes, "filter", open);
    EXPECT_FALSE(blocked()) << "open, collapse " << collapse;
    set_sieve_cut_diameter(b, planes, "filter", 0.0);
    EXPECT_TRUE(blocked()) << "shut again, collapse " << collapse;
    EXPECT_THROW(set_sieve_cut_diameter(b, planes, "top", 0.0), InputError);
    EXPECT_THROW(set_sieve_cut_diameter(b, planes, "valve", 0.0), InputError);
  }
}

TEST(ParticleBoundaries, BoxAndPipeCollapseTheirFlatEnds) {
  // Box: inlet and outlet are flat, the four side walls one folded patch; filter at x = 0.5.
  const mesh::Mesh box = mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 1), 4, 4, 4, true, 0.5});
  const std::vector<ParticleRule> rules = {
      patch("inlet", PlaneInteraction::escape), patch("outlet", PlaneInteraction::escape),
      patch("walls", PlaneInteraction::stick),
      zone(box.face_zones()[0].name, PlaneInteraction::sieve, Vec3(0.1, 0.5, 0.5), 3e-4)};
  const ParticleBoundaries b = build_particle_boundaries(box, rules);
  ASSERT_EQ(b.planes.size(), 3u);  // zone, then the escape patches
  EXPECT_EQ(b.planes[0].normal, Vec3(-1, 0, 0));
  EXPECT_EQ(b.planes[0].point.x(), 0.5);
  EXPECT_EQ(b.planes[0].interaction, PlaneInteraction::sieve);
  EXPECT_EQ(b.planes[0].cut_diameter, 3e-4);
  EXPECT_EQ(b.planes[1].name, "inlet");
  EXPECT_EQ(b.planes[1].normal, Vec3(1, 0, 0));
  EXPECT_EQ(b.planes[2].normal, Vec3(-1, 0, 0));
  EXPECT_EQ(b.planes[2].point.x(), 1.0);
  ASSERT_NE(b.faces, nullptr);
  EXPECT_EQ(b.faces->n_faces(), box.find_patch("walls")->size);
  EXPECT_EQ(b.parts[2].faces.size(), static_cast<std::size_t>(box.find_patch("walls")->size));
  EXPECT_TRUE(b.parts[2].planes.empty());

  // Gmsh pipe: flat disks at x = 0, 0.4 (filter) and 1; the curved wall stays faces.
  mesh_gmsh::GmshPipeSpec spec;
  spec.diameter = 0.5;
  spec.length = 1.0;
  spec.cell_size = 0.2;
  spec.filter_x = 0.4;
  const mesh::Mesh pipe = mesh_gmsh::make_gmsh_pipe_3d(spec);
  const std::vector<ParticleRule> pipe_rules = {
      patch("inlet", PlaneInteraction::escape), patch("outlet", PlaneInteraction::escape),
      patch("walls", PlaneInteraction::block),
      zone("filter", PlaneInteraction::block, Vec3(0.1, 0, 0))};
  const ParticleBoundaries p = build_particle_boundaries(pipe, pipe_rules);
  ASSERT_EQ(p.planes.size(), 3u);
  EXPECT_EQ(p.planes[0].name, "filter");
  EXPECT_EQ(p.planes[0].normal, Vec3(-1, 0, 0));
  EXPECT_NEAR(p.planes[0].point.x(), 0.4, 1e-12);
  EXPECT_EQ(p.planes[1].normal, Vec3(1, 0, 0));
  EXPECT_NEAR(p.planes[1].point.x(), 0.0, 1e-12);
  EXPECT_EQ(p.planes[2].normal, Vec3(-1, 0, 0));
  EXPECT_NEAR(p.planes[2].point.x(), 1.0, 1e-12);
  ASSERT_NE(p.faces, nullptr);
  EXPECT_EQ(p.faces->n_faces(), pipe.find_patch("walls")->size);
}

// L-shaped domain [0,2]x[0,1] u [0,1]x[1,2]; patches: floor (y = 0), step (y = 1, x in
// [1, 2]), riser (x = 1, y in [1, 2]), rest (the other sides).
mesh::Mesh l_shape() {
  std::vector<Vec3> pts;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) pts.emplace_back(i, j, 0);
  pts.pop_back();  // (2, 2)
  auto id = [](Index i, Index j) { return i + 3 * j; };
  mesh::CellList cells;
  cells.add(mesh::CellType::quad, {id(0, 0), id(1, 0), id(1, 1), id(0, 1)});
  cells.add(mesh::CellType::quad, {id(1, 0), id(2, 0), id(2, 1), id(1, 1)});
  cells.add(mesh::CellType::quad, {id(0, 1), id(1, 1), id(1, 2), id(0, 2)});
  using mesh::ParticleInteraction;
  using mesh::PatchKind;
  std::vector<mesh::Patch> patches = {{"floor", PatchKind::wall, ParticleInteraction::block, 0, 0},
                                      {"step", PatchKind::wall, ParticleInteraction::block, 0, 0},
                                      {"riser", PatchKind::wall, ParticleInteraction::block, 0, 0},
                                      {"rest", PatchKind::wall, ParticleInteraction::block, 0, 0}};
  const auto pts_copy = pts;
  return mesh::build_mesh_from_cells(2, std::move(pts), cells, std::move(patches),
                                     [pts_copy](std::span<const Index> fp) {
                                       const Vec3 a = pts_copy[fp[0]], b = pts_copy[fp[1]];
                                       if (a.y() == 0 && b.y() == 0) return Index{0};
                                       if (a.y() == 1 && b.y() == 1) return Index{1};
                                       if (a.x() == 1 && b.x() == 1) return Index{2};
                                       return Index{3};
                                     });
}

TEST(ParticleBoundaries, FlatWallWithTheDomainOnBothSidesStaysFaces) {
  const mesh::Mesh m = l_shape();
  const std::vector<ParticleRule> rules = {
      patch("floor", PlaneInteraction::block), patch("step", PlaneInteraction::block),
      patch("riser", PlaneInteraction::block), patch("rest", PlaneInteraction::block)};
  const ParticleBoundaries b = build_particle_boundaries(m, rules);
  // The floor's line has the whole domain above it; the step's line y = 1 has the upper arm
  // above it (outside the step), the riser's x = 1 the right arm beyond it; the rest is
  // folded (not flat).
  ASSERT_EQ(b.planes.size(), 1u);
  EXPECT_EQ(b.planes[0].name, "floor");
  EXPECT_EQ(b.planes[0].normal, Vec3(0, 1, 0));
  EXPECT_EQ(b.planes[0].point, Vec3(0.5, 0, 0));  // the centroid of its first face
  ASSERT_NE(b.faces, nullptr);
  EXPECT_EQ(b.parts[1].faces.size(), 1u);
  EXPECT_EQ(b.parts[2].faces.size(), 1u);
  EXPECT_EQ(b.parts[3].faces.size(), 4u);  // x = 0 (2), x = 2 and y = 2
}

// [0,2]x[0,1] with two quads below y = 0.5 (split at x = 1) and one pentagon above it, or
// 2 x 2 quads; internal faces on x = 1 below `zone_top` form the zone "screen".
mesh::Mesh split_box(bool pentagon_on_top, Real zone_top) {
  std::vector<Vec3> pts = {Vec3(0, 0, 0),   Vec3(1, 0, 0),   Vec3(2, 0, 0),
                           Vec3(0, 0.5, 0), Vec3(1, 0.5, 0), Vec3(2, 0.5, 0),
                           Vec3(0, 1, 0),   Vec3(1, 1, 0),   Vec3(2, 1, 0)};
  mesh::CellList cells;
  cells.add(mesh::CellType::quad, {0, 1, 4, 3});
  cells.add(mesh::CellType::quad, {1, 2, 5, 4});
  if (pentagon_on_top) {
    pts.erase(pts.begin() + 7);  // (1, 1) unused
    cells.add(mesh::CellType::polygon, {3, 4, 5, 7, 6});
  } else {
    cells.add(mesh::CellType::quad, {3, 4, 7, 6});
    cells.add(mesh::CellType::quad, {4, 5, 8, 7});
  }
  const auto pts_copy = pts;
  return mesh::build_mesh_from_cells(
      2, std::move(pts), cells,
      {{"walls", mesh::PatchKind::wall, mesh::ParticleInteraction::block, 0, 0}},
      [](std::span<const Index>) { return Index{0}; }, {{"screen", "filter", {}}},
      [pts_copy, zone_top](std::span<const Index> fp) {
        const Vec3 a = pts_copy[fp[0]], b = pts_copy[fp[1]];
        return a.x() == 1 && b.x() == 1 && std::max(a.y(), b.y()) <= zone_top ? Index{0}
                                                                              : kInvalidIndex;
      });
}

TEST(ParticleBoundaries, ZoneCollapsesOnlyWhereItIsTheWholeCut) {
  const std::vector<ParticleRule> rules = {
      patch("walls", PlaneInteraction::block),
      zone("screen", PlaneInteraction::block, Vec3(0.2, 0.2, 0))};
  {  // the zone spans the domain: a plane, facing the side point
    const ParticleBoundaries b = build_particle_boundaries(split_box(false, 1.0), rules);
    ASSERT_EQ(b.planes.size(), 1u);
    EXPECT_EQ(b.planes[0].name, "screen");
    EXPECT_EQ(b.planes[0].normal, Vec3(-1, 0, 0));
    EXPECT_EQ(b.planes[0].point, Vec3(1, 0.25, 0));
  }
  {  // only its lower half: the face x = 1, y in [0.5, 1] lies in its line
    const ParticleBoundaries b = build_particle_boundaries(split_box(false, 0.5), rules);
    EXPECT_TRUE(b.planes.empty());
    EXPECT_EQ(b.parts[1].faces.size(), 1u);
  }
  {  // its line cuts the pentagon above it
    const ParticleBoundaries b = build_particle_boundaries(split_box(true, 0.5), rules);
    EXPECT_TRUE(b.planes.empty());
    EXPECT_EQ(b.parts[1].faces.size(), 1u);
  }
}

void expect_input_error(const mesh::Mesh& m, const std::vector<ParticleRule>& rules,
                        const std::vector<std::string>& words) {
  try {
    build_particle_boundaries(m, rules);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const std::string& w : words)
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

TEST(ParticleBoundaries, MistakesAreInputErrors) {
  const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 20, 5, 1.0, false, 0.05});
  auto rules = channel_rules(0.025);
  rules[0].name = "inflow";
  expect_input_error(m, rules, {"inflow", "inlet, outlet, bottom, top"});
  rules = channel_rules(0.025);
  rules[4].name = "screen";
  expect_input_error(m, rules, {"screen", "filter"});
  rules = channel_rules(0.025);
  rules.erase(rules.begin(), rules.begin() + 2);
  expect_input_error(m, rules, {"inlet, outlet"});
  rules = channel_rules(0.025);
  rules.push_back(patch("top", PlaneInteraction::stick));
  expect_input_error(m, rules, {"top", "two rules"});
  rules = channel_rules(0.025);
  rules[4].interaction = PlaneInteraction::escape;
  expect_input_error(m, rules, {"filter", "escape"});
  rules = channel_rules(0.025);
  rules[4].interaction = PlaneInteraction::sieve;
  rules[4].cut_diameter = -1e-4;
  expect_input_error(m, rules, {"filter", "cut diameter"});
  // A face zone without faces.
  const mesh::Mesh empty_zone = mesh::build_mesh_from_cells(
      2, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)},
      [] {
        mesh::CellList c;
        c.add(mesh::CellType::quad, {0, 1, 2, 3});
        return c;
      }(),
      {{"walls", mesh::PatchKind::wall, mesh::ParticleInteraction::block, 0, 0}},
      [](std::span<const Index>) { return Index{0}; }, {{"screen", "filter", {}}},
      [](std::span<const Index>) { return kInvalidIndex; });
  expect_input_error(empty_zone,
                     {patch("walls", PlaneInteraction::block),
                      zone("screen", PlaneInteraction::block, std::nullopt)},
                     {"screen", "no faces"});
}

TEST(CollapseToPlane, SnapsOnlyNearAnAxis) {
  EXPECT_EQ(snap_to_axis(Vec3(1e-13, 1, 0).normalized()), Vec3(0, 1, 0));
  EXPECT_EQ(snap_to_axis(Vec3(0, -3e-13, -1).normalized()), Vec3(0, 0, -1));
  const Vec3 tilted = Vec3(1e-11, 1, 0).normalized();
  EXPECT_EQ(snap_to_axis(tilted), tilted);
  const Vec3 diagonal = Vec3(1, 1, 0).normalized();
  EXPECT_EQ(snap_to_axis(diagonal), diagonal);
}

}  // namespace
}  // namespace frazil::coupling
