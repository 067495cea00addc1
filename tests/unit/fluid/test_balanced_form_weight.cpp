// Where the cell velocities are rebuilt in the balanced form (fluid/balanced_form_weight.hpp):
// w = (1 - max sigma)^k over a cell and its face neighbours, sigma the share of the relaxed
// diagonal held by the porous sink and the implicit particle drag. Checked on a row of
// rectangles against the formula evaluated from the inputs, not from the code's output.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fluid/balanced_form_weight.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {
namespace {

// A 6 x 1 row of 1 mm cells; a~ = 4 per cell (relaxed, alpha = 0.5), no porous sink.
struct Row {
  mesh::Mesh m = mesh::make_channel_2d({6e-3, 1e-3, 6, 1, 1.0, false, std::nullopt});
  MomentumSystem sys;
  std::vector<Real> s_p = std::vector<Real>(6, 0.0);
  Row() {
    sys.alpha = 0.5;
    sys.a_tilde.assign(6, 4.0);
    sys.porous_sink.assign(6, 0.0);
  }
  Index cell_at(Real x) const {
    for (Index c = 0; c < m.n_cells(); ++c)
      if (std::abs(m.cell_centroid(c).x() - x) < 1e-9) return c;
    ADD_FAILURE() << "no cell at x = " << x;
    return 0;
  }
};

TEST(BalancedFormWeight, OneInClearFluid) {
  Row row;
  for (const Real w : balanced_form_weight(row.m, row.sys, row.s_p)) EXPECT_EQ(w, 1.0);
}

TEST(BalancedFormWeight, DragShareOfTheDiagonalReachesTheFaceNeighboursOnly) {
  Row row;
  // Cell 3 (x = 2.5 mm): V S_p / alpha = 1e-6 * 1e6 / 0.5 = 2, half of a~ = 4.
  const Index drag = row.cell_at(2.5e-3);
  row.s_p[static_cast<std::size_t>(drag)] = 1e6;
  const std::vector<Real> w = balanced_form_weight(row.m, row.sys, row.s_p);
  const Real expected = std::pow(0.5, 16.0);
  for (const Real x : {1.5e-3, 2.5e-3, 3.5e-3}) EXPECT_DOUBLE_EQ(w[row.cell_at(x)], expected);
  for (const Real x : {0.5e-3, 4.5e-3, 5.5e-3}) EXPECT_EQ(w[row.cell_at(x)], 1.0);
}

TEST(BalancedFormWeight, PorousSinkCountsAndTheLargestShareWins) {
  Row row;
  row.sys.porous_sink[row.cell_at(0.5e-3)] = 1.0;                  // a quarter of a~
  row.s_p[static_cast<std::size_t>(row.cell_at(1.5e-3))] = 1.5e6;  // 3 of 4
  const std::vector<Real> w = balanced_form_weight(row.m, row.sys, row.s_p);
  EXPECT_DOUBLE_EQ(w[row.cell_at(0.5e-3)], std::pow(0.25, 16.0));  // its neighbour's 3/4
  EXPECT_DOUBLE_EQ(w[row.cell_at(2.5e-3)], std::pow(0.25, 16.0));
  EXPECT_EQ(w[row.cell_at(3.5e-3)], 1.0);
}

}  // namespace
}  // namespace frazil::fluid
