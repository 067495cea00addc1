// Mesh geometry on generated meshes: volumes sum to the domain, cells are closed, patches and
// the filter zone are where the spec puts them. Expected values are analytic, not code output.

#include <cmath>

#include <gtest/gtest.h>

#include "mesh/mesh.hpp"

namespace frazil::mesh {
namespace {

// Sum over a cell of its outward area vectors, relative to the sum of face areas.
Real closure(const Mesh& m, Index c) {
  Vec3 s = Vec3::Zero();
  Real scale = 0.0;
  for (Index f : m.cell_faces(c)) {
    s += m.owner(f) == c ? m.face_area_vector(f) : Vec3(-m.face_area_vector(f));
    scale += m.face_area(f);
  }
  return s.norm() / scale;
}

Real patch_area(const Mesh& m, const std::string& name) {
  const Patch* p = m.find_patch(name);
  EXPECT_NE(p, nullptr) << name;
  Real a = 0.0;
  for (Index f = p->start; f < p->start + p->size; ++f) a += m.face_area(f);
  return a;
}

struct ChannelCase {
  bool triangles;
  Real grading;
};

class ChannelGeometry : public ::testing::TestWithParam<ChannelCase> {};

TEST_P(ChannelGeometry, AreasPatchesAndFilter) {
  ChannelSpec spec{2.0, 0.5, 8, 5};
  spec.grading_y = GetParam().grading;
  spec.triangles = GetParam().triangles;
  spec.filter_x = 0.8;  // 0.8 / 0.25 = 3.2 -> grid line i = 3, x = 0.75
  const Mesh m = make_channel_2d(spec);
  EXPECT_EQ(m.dim(), 2);
  EXPECT_EQ(m.n_cells(), 40 * (spec.triangles ? 2 : 1));
  EXPECT_NEAR(m.total_volume(), 1.0, 1e-14);
  Real sum = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_GT(m.cell_volume(c), 0.0);
    EXPECT_LT(closure(m, c), 1e-14);
    sum += m.cell_volume(c);
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
  EXPECT_NEAR(patch_area(m, "inlet"), 0.5, 1e-14);
  EXPECT_NEAR(patch_area(m, "outlet"), 0.5, 1e-14);
  EXPECT_NEAR(patch_area(m, "bottom"), 2.0, 1e-14);
  EXPECT_NEAR(patch_area(m, "top"), 2.0, 1e-14);
  EXPECT_EQ(m.find_patch("outlet")->interaction, ParticleInteraction::escape);
  EXPECT_EQ(m.find_patch("top")->kind, PatchKind::wall);
  // Outward normals: inlet points to -x, top to +y.
  const Patch* inlet = m.find_patch("inlet");
  EXPECT_NEAR(m.face_area_vector(inlet->start).normalized().x(), -1.0, 1e-15);
  const Patch* top = m.find_patch("top");
  EXPECT_NEAR(m.face_area_vector(top->start).normalized().y(), 1.0, 1e-15);
  const FaceZone* filter = m.find_zone("filter");
  ASSERT_NE(filter, nullptr);
  EXPECT_EQ(filter->faces.size(), 5u);
  Real length = 0.0;
  for (Index f : filter->faces) {
    EXPECT_NEAR(m.face_centroid(f).x(), 0.75, 1e-15);
    EXPECT_FALSE(m.is_boundary_face(f));
    length += m.face_area(f);
  }
  EXPECT_NEAR(length, 0.5, 1e-14);
  // Generated filter faces are owned by the upstream cell: S_f points downstream (+x).
  for (Index f : filter->faces) EXPECT_GT(m.face_area_vector(f).x(), 0.0);
  // Grading: top row height / bottom row height = grading (quads: cell 0 vs last row).
  if (!spec.triangles) {
    const Real h0 = m.cell_volume(0) / 0.25;
    const Real h1 = m.cell_volume(m.n_cells() - 1) / 0.25;
    EXPECT_NEAR(h1 / h0, spec.grading_y, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Mesh, ChannelGeometry,
                         ::testing::Values(ChannelCase{false, 1.0}, ChannelCase{false, 4.0},
                                           ChannelCase{true, 1.0}, ChannelCase{true, 0.25}));

class BoxGeometry : public ::testing::TestWithParam<bool> {};

TEST_P(BoxGeometry, VolumesPatchesAndFilter) {
  BoxSpec spec{Vec3(-1, 0, 0), Vec3(2, 2, 1), 6, 2, 3};
  spec.tetrahedra = GetParam();
  spec.filter_x = 0.3;  // cells of width 0.5: lines at -1, -0.5, 0, 0.5, ... -> snaps to 0.5
  const Mesh m = make_box_3d(spec);
  EXPECT_EQ(m.dim(), 3);
  EXPECT_EQ(m.n_cells(), 36 * (spec.tetrahedra ? 6 : 1));
  EXPECT_NEAR(m.total_volume(), 6.0, 1e-13);
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_GT(m.cell_volume(c), 0.0);
    EXPECT_LT(closure(m, c), 1e-14);
  }
  EXPECT_NEAR(patch_area(m, "inlet"), 2.0, 1e-13);
  EXPECT_NEAR(patch_area(m, "outlet"), 2.0, 1e-13);
  EXPECT_NEAR(patch_area(m, "walls"), 2 * 3.0 * 2.0 + 2 * 3.0 * 1.0, 1e-13);
  const FaceZone* filter = m.find_zone("filter");
  ASSERT_NE(filter, nullptr);
  Real area = 0.0;
  for (Index f : filter->faces) {
    EXPECT_NEAR(m.face_centroid(f).x(), 0.5, 1e-15);
    area += m.face_area(f);
  }
  EXPECT_NEAR(area, 2.0, 1e-13);
  for (Index f : filter->faces) {
    EXPECT_NEAR(m.face_area_vector(f).normalized().x(), 1.0, 1e-14);  // downstream
  }
  // Hexes: every centroid is the box centre of its cell, on the half grid.
  if (!spec.tetrahedra) {
    for (Index c = 0; c < m.n_cells(); ++c) {
      const Vec3 x = m.cell_centroid(c);
      EXPECT_NEAR(std::fmod(x.x() + 1.0, 0.5), 0.25, 1e-13);
      EXPECT_NEAR(m.cell_volume(c), 1.0 / 6.0, 1e-15);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Mesh, BoxGeometry, ::testing::Values(false, true));

}  // namespace
}  // namespace frazil::mesh
