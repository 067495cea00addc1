// CSR pattern, triplet assembly (duplicates summed) and the matrix-vector product.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "linalg/csr_matrix.hpp"

namespace frazil::linalg {
namespace {

TEST(CsrMatrix, TripletsAreSummedAndSorted) {
  TripletAssembler t(3, 3);
  t.add(0, 0, 2.0);
  t.add(2, 1, -1.0);
  t.add(0, 0, 3.0);  // duplicate: summed
  t.add(1, 2, 4.0);
  t.add(0, 2, 1.0);
  const CsrMatrix m = t.build();
  EXPECT_EQ(m.nnz(), 4);
  EXPECT_DOUBLE_EQ(m.values()[static_cast<std::size_t>(m.find(0, 0))], 5.0);
  EXPECT_EQ(m.find(1, 1), kInvalidIndex);
  EXPECT_EQ(m.diagonal_positions()[1], kInvalidIndex);
  const std::vector<Real> x{1.0, 2.0, 3.0};
  std::vector<Real> y(3);
  m.multiply(x, y);
  EXPECT_DOUBLE_EQ(y[0], 5.0 * 1.0 + 1.0 * 3.0);
  EXPECT_DOUBLE_EQ(y[1], 4.0 * 3.0);
  EXPECT_DOUBLE_EQ(y[2], -1.0 * 2.0);
  std::vector<Real> r(3);
  const std::vector<Real> b{8.0, 12.0, -1.0};
  EXPECT_DOUBLE_EQ(m.residual(b, x, r), 1.0);
  EXPECT_DOUBLE_EQ(r[2], 1.0);
}

TEST(CsrMatrix, OutOfRangeEntryIsAnInputError) {
  EXPECT_THROW(CsrMatrix::from_pattern(2, 2, {{0, 0}, {2, 1}}), InputError);
}

}  // namespace
}  // namespace frazil::linalg
