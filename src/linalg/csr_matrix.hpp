#pragma once
// Compressed-sparse-row matrix with a fixed sparsity pattern, and a triplet assembler.
//
// The finite-volume operators of src/fluid have a pattern fixed by the mesh (diagonal plus one
// entry per internal face and side), so the pattern is built once and only the values are
// re-assembled every outer iteration. Storage is plain arrays (row offsets, sorted column
// indices, values) so that any backend (Eigen now, PETSc later) can wrap it without a copy of
// the pattern logic. Duplicate (row, col) pairs given to the builders are merged (values summed).

#include <span>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace frazil::linalg {

class CsrMatrix {
 public:
  CsrMatrix() = default;
  // Pattern from (row, col) pairs; values start at zero. Throws InputError on out-of-range.
  static CsrMatrix from_pattern(Index n_rows, Index n_cols,
                                std::vector<std::pair<Index, Index>> entries);

  Index n_rows() const { return n_rows_; }
  Index n_cols() const { return n_cols_; }
  Index nnz() const { return static_cast<Index>(cols_.size()); }
  std::span<const Index> row_offsets() const { return offsets_; }
  std::span<const Index> col_indices() const { return cols_; }
  std::span<Real> values() { return values_; }
  std::span<const Real> values() const { return values_; }

  // Position of (row, col) in values(), or kInvalidIndex if it is not in the pattern.
  Index find(Index row, Index col) const;
  // Position of the diagonal entry of each row (kInvalidIndex if absent).
  const std::vector<Index>& diagonal_positions() const { return diag_; }
  Real diagonal(Index row) const { return values_[static_cast<std::size_t>(diag_[row])]; }

  void set_zero();
  // y = A x.
  void multiply(std::span<const Real> x, std::span<Real> y) const;
  // r = b - A x; returns the Euclidean norm of r.
  Real residual(std::span<const Real> b, std::span<const Real> x, std::span<Real> r) const;

 private:
  Index n_rows_ = 0;
  Index n_cols_ = 0;
  std::vector<Index> offsets_{0};
  std::vector<Index> cols_;
  std::vector<Real> values_;
  std::vector<Index> diag_;
};

// Collects (row, col, value) and builds a CsrMatrix with duplicates summed. For one-off
// matrices (tests, set-up); hot loops assemble into a fixed pattern through CsrMatrix::find.
class TripletAssembler {
 public:
  TripletAssembler(Index n_rows, Index n_cols) : n_rows_(n_rows), n_cols_(n_cols) {}
  void add(Index row, Index col, Real value) { entries_.push_back({row, col, value}); }
  CsrMatrix build() const;

 private:
  struct Entry {
    Index row, col;
    Real value;
  };
  Index n_rows_, n_cols_;
  std::vector<Entry> entries_;
};

}  // namespace frazil::linalg
