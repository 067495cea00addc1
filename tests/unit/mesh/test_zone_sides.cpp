// The two sides of a face zone (mesh/zone_sides.hpp): a filter across a channel splits the cells
// into those left and right of its line, each labelled by its smallest cell id; a zone that
// covers part of the line only leaves one side; a staircase zone, which no plane describes,
// still splits the cells into the two sides of the staircase; a boundary face is refused.
#include "mesh/zone_sides.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "mesh_test_helpers.hpp"

namespace frazil::mesh {
namespace {

// The label that every cell satisfying `pred` should carry: the smallest such cell id.
template <class Pred>
Index smallest_cell(const Mesh& m, Pred pred) {
  for (Index c = 0; c < m.n_cells(); ++c)
    if (pred(c)) return c;
  return kInvalidIndex;
}

TEST(MeshZoneSides, AFilterAcrossAChannelSplitsItAtItsLine) {
  const Real xf = 0.75;
  const Mesh m = make_channel_2d({2.0, 0.5, 8, 5, 1.0, true, xf});
  const FaceZone& z = *m.find_zone("filter");
  const std::vector<Index> side = zone_sides(m, z.faces);
  auto left = [&](Index c) { return m.cell_centroid(c).x() < xf; };
  const Index l = smallest_cell(m, left);
  const Index r = smallest_cell(m, [&](Index c) { return !left(c); });
  ASSERT_NE(l, r);
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_EQ(side[c], left(c) ? l : r) << "cell " << c;
  EXPECT_TRUE(zone_separates(m, z.faces, side));
}

TEST(MeshZoneSides, APartialZoneLeavesOneSide) {
  const Mesh m = make_channel_2d({2.0, 0.5, 8, 5, 1.0, false, 0.75});
  std::vector<Index> part = m.find_zone("filter")->faces;
  part.pop_back();
  const std::vector<Index> side = zone_sides(m, part);
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_EQ(side[c], 0);
  EXPECT_FALSE(zone_separates(m, part, side));
}

TEST(MeshZoneSides, AStaircaseZoneSplitsTheCellsAtTheSteps) {
  // Uniform nx x ny quads; cell (i, j) is upstream when i < s(j), s(j) = 2 + j: the zone is every
  // internal face between an upstream and a downstream cell (vertical and horizontal ones).
  const Index nx = 10, ny = 5;
  const Real h = 0.1;
  const Mesh m = make_channel_2d({nx * h, ny * h, nx, ny});
  auto upstream = [&](Index c) {
    const Vec3& x = m.cell_centroid(c);
    return std::floor(x.x() / h) < 2 + std::floor(x.y() / h);
  };
  std::vector<Index> faces;
  for (Index f = 0; f < m.n_internal_faces(); ++f)
    if (upstream(m.owner(f)) != upstream(m.neighbour(f))) faces.push_back(f);
  ASSERT_EQ(faces.size(), static_cast<std::size_t>(2 * ny - 1));  // ny vertical, ny - 1 steps
  const std::vector<Index> side = zone_sides(m, faces);
  const Index u = smallest_cell(m, upstream);
  const Index d = smallest_cell(m, [&](Index c) { return !upstream(c); });
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_EQ(side[c], upstream(c) ? u : d) << "cell " << c;
}

TEST(MeshZoneSides, ABoundaryFaceIsRefused) {
  const Mesh m = make_channel_2d({2.0, 0.5, 8, 5});
  const std::vector<Index> faces{m.n_internal_faces()};
  EXPECT_THROW(zone_sides(m, faces), InputError);
}

}  // namespace
}  // namespace frazil::mesh
