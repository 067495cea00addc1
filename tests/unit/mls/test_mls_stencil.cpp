// Stencils of method.md §1.6: kd-tree k-NN against brute force, the default sizes,
// the +50 % boundary enlargement, extra (boundary) points joining by radius with ids
// after the nodes, CSR layout, the whole shell of tied nodes (complete_ties), and errors on
// bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "mls/stencil.hpp"
#include "point_sets.hpp"

namespace frazil::mls {
namespace {

using testing::CloudKind;

TEST(MlsStencil, DefaultSizesFollowTheTable) {
  EXPECT_EQ(default_stencil_size(2, 1), 9);
  EXPECT_EQ(default_stencil_size(2, 2), 16);
  EXPECT_EQ(default_stencil_size(2, 3), 25);
  EXPECT_EQ(default_stencil_size(3, 1), 15);
  EXPECT_EQ(default_stencil_size(3, 2), 30);
  EXPECT_EQ(default_stencil_size(3, 3), 56);
}

TEST(MlsStencil, KnnMatchesBruteForce) {
  for (int dim : {2, 3}) {
    const auto cloud = testing::make_cloud(dim, CloudKind::jittered, dim == 2 ? 20 : 7, 3);
    StencilBuilder builder(dim, cloud);
    for (int p : {1, 2, 3}) {
      StencilOptions so;
      so.dim = dim;
      so.degree = p;
      const Stencils st = builder.build(cloud, so);
      ASSERT_EQ(st.size(), static_cast<Index>(cloud.size()));
      for (Index i = 0; i < st.size(); ++i) {
        const auto row = st[i];
        ASSERT_EQ(static_cast<int>(row.size()), default_stencil_size(dim, p));
        EXPECT_EQ(row[0], i);  // the owner is its own nearest node
        // Same distances as the brute-force neighbours (ids may differ only on ties).
        const auto ref = testing::brute_knn(cloud, cloud[i], static_cast<int>(row.size()));
        for (std::size_t j = 0; j < row.size(); ++j) {
          EXPECT_NEAR((cloud[row[j]] - cloud[i]).norm(), (cloud[ref[j]] - cloud[i]).norm(), 1e-14);
        }
      }
    }
  }
}

TEST(MlsStencil, BoundaryFlagEnlargesByHalf) {
  const auto cloud = testing::make_cloud(2, CloudKind::structured, 10);
  StencilBuilder builder(2, cloud);
  std::vector<std::uint8_t> flag(cloud.size(), 0);
  flag[0] = 1;
  StencilOptions so;
  so.degree = 2;
  const Stencils st = builder.build(cloud, so, flag);
  EXPECT_EQ(st[0].size(), 24u);  // ceil(1.5 × 16)
  EXPECT_EQ(st[1].size(), 16u);
  EXPECT_EQ(st.max_size(), 24);
  EXPECT_EQ(st.offsets.back(), static_cast<Index>(st.nodes.size()));
}

TEST(MlsStencil, ExtraPointsJoinWithinTheStencilRadius) {
  const int n = 10;
  const auto cloud = testing::make_cloud(2, CloudKind::structured, n);
  // Boundary "face centroids" on the bottom wall y = 0.
  std::vector<Vec3> wall;
  for (int i = 0; i < n; ++i) wall.emplace_back((i + 0.5) / n, 0.0, 0.0);
  StencilBuilder builder(2, cloud, wall);
  EXPECT_EQ(builder.n_total(), static_cast<Index>(cloud.size() + wall.size()));
  StencilOptions so;
  so.degree = 1;
  const Stencils st = builder.build(cloud, so);
  for (Index i = 0; i < st.size(); ++i) {
    Real radius = 0.0;
    int n_extra = 0;
    for (Index id : st[i]) {
      if (id < builder.n_nodes()) radius = std::max(radius, (cloud[id] - cloud[i]).norm());
    }
    for (Index id : st[i]) {
      if (id >= builder.n_nodes()) {
        ++n_extra;
        EXPECT_LE((builder.position(id) - cloud[i]).norm(), radius * (1 + 1e-12));
        EXPECT_EQ(builder.position(id), wall[id - builder.n_nodes()]);
      }
    }
    // Cells of the first row (y = h/2) see the wall points below them (distance h/2 and
    // sqrt(1.25) h ≤ √2 h radius); cells of the third row and above do not.
    if (cloud[i].y() < 0.1) {
      EXPECT_GE(n_extra, 2) << "cell " << i;
    }
    if (cloud[i].y() > 0.2) {
      EXPECT_EQ(n_extra, 0) << "cell " << i;
    }
  }
}

// Uniform grid, p = 2 (k = 16): the 16 nearest of an interior centre are the 13 nodes within
// 2h plus 3 of the 8 tied at √5 h, so the plain stencil is not mirror-symmetric; with
// complete_ties it holds all 21 nodes within √5 h and is symmetric under x -> −x, y -> −y
// and x <-> y about the owner. Near the corner (boundary factor 1.5, k = 24) the shell is
// completed the same way: every node within the farthest distance is in the stencil.
TEST(MlsStencil, CompleteTiesTakesTheWholeShell) {
  const int n = 12;
  const Real h = 1.0 / n;
  const auto cloud = testing::make_cloud(2, CloudKind::structured, n);
  StencilBuilder builder(2, cloud);
  std::vector<std::uint8_t> flag(cloud.size(), 0);
  flag[0] = 1;
  auto id_at = [&](const Vec3& x) -> Index {
    for (std::size_t j = 0; j < cloud.size(); ++j) {
      if ((cloud[j] - x).norm() < 1e-9) return static_cast<Index>(j);
    }
    return kInvalidIndex;
  };
  for (const bool ties : {false, true}) {
    StencilOptions so;
    so.degree = 2;
    so.complete_ties = ties;
    const Stencils st = builder.build(cloud, so, flag);
    const Index owner = id_at(Vec3(6.5 * h, 5.5 * h, 0.0));
    ASSERT_NE(owner, kInvalidIndex);
    const auto row = st[owner];
    EXPECT_EQ(row.size(), ties ? 21u : 16u);
    EXPECT_EQ(row[0], owner);
    bool symmetric = true;
    for (const Index id : row) {
      const Vec3 r = cloud[id] - cloud[owner];
      for (const Vec3& image :
           {Vec3(-r.x(), r.y(), 0.0), Vec3(r.x(), -r.y(), 0.0), Vec3(r.y(), r.x(), 0.0)}) {
        const Index j = id_at(cloud[owner] + image);
        symmetric = symmetric && std::find(row.begin(), row.end(), j) != row.end();
      }
    }
    EXPECT_EQ(symmetric, ties);
    // Corner owner: nothing within the stencil radius is left out when ties are completed.
    const auto corner = st[0];
    Real radius = 0.0;
    for (const Index id : corner) radius = std::max(radius, (cloud[id] - cloud[0]).norm());
    Index inside = 0;
    for (const Vec3& x : cloud) inside += (x - cloud[0]).norm() <= radius * (1 + 1e-12) ? 1 : 0;
    if (ties) {
      EXPECT_EQ(static_cast<Index>(corner.size()), inside);
    } else {
      EXPECT_EQ(corner.size(), 24u);
    }
  }
}

TEST(MlsStencil, SmallCloudGivesWhatExists) {
  const std::vector<Vec3> cloud = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  StencilBuilder builder(2, cloud);
  StencilOptions so;
  const Stencils st = builder.build(cloud, so);
  for (Index i = 0; i < 3; ++i) EXPECT_EQ(st[i].size(), 3u);
}

TEST(MlsStencil, BadInputThrows) {
  const auto cloud = testing::make_cloud(2, CloudKind::structured, 4);
  StencilBuilder builder(2, cloud);
  StencilOptions so;
  so.boundary_factor = 0.5;
  EXPECT_THROW(builder.build(cloud, so), InputError);
  so = StencilOptions{};
  so.dim = 3;
  EXPECT_THROW(builder.build(cloud, so), InputError);
  so = StencilOptions{};
  std::vector<std::uint8_t> wrong(3, 0);
  EXPECT_THROW(builder.build(cloud, so, wrong), InputError);
  EXPECT_THROW(StencilBuilder(4, cloud), InputError);
}

}  // namespace
}  // namespace frazil::mls
