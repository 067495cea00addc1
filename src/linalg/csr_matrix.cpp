#include "linalg/csr_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace frazil::linalg {

CsrMatrix CsrMatrix::from_pattern(Index n_rows, Index n_cols,
                                  std::vector<std::pair<Index, Index>> entries) {
  if (n_rows < 0 || n_cols < 0) throw InputError("CsrMatrix: negative dimensions");
  for (const auto& [r, c] : entries) {
    if (r < 0 || r >= n_rows || c < 0 || c >= n_cols) {
      throw InputError("CsrMatrix: entry (" + std::to_string(r) + ", " + std::to_string(c) +
                       ") outside a " + std::to_string(n_rows) + "x" + std::to_string(n_cols) +
                       " matrix");
    }
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  CsrMatrix m;
  m.n_rows_ = n_rows;
  m.n_cols_ = n_cols;
  m.offsets_.assign(static_cast<std::size_t>(n_rows) + 1, 0);
  m.cols_.reserve(entries.size());
  for (const auto& [r, c] : entries) {
    ++m.offsets_[static_cast<std::size_t>(r) + 1];
    m.cols_.push_back(c);
  }
  for (Index r = 0; r < n_rows; ++r) m.offsets_[r + 1] += m.offsets_[r];
  m.values_.assign(m.cols_.size(), 0.0);
  m.diag_.assign(static_cast<std::size_t>(n_rows), kInvalidIndex);
  for (Index r = 0; r < n_rows; ++r) m.diag_[r] = m.find(r, r);
  return m;
}

Index CsrMatrix::find(Index row, Index col) const {
  const auto begin = cols_.begin() + offsets_[row];
  const auto end = cols_.begin() + offsets_[row + 1];
  const auto it = std::lower_bound(begin, end, col);
  if (it == end || *it != col) return kInvalidIndex;
  return static_cast<Index>(it - cols_.begin());
}

void CsrMatrix::set_zero() {
  std::fill(values_.begin(), values_.end(), 0.0);
}

void CsrMatrix::multiply(std::span<const Real> x, std::span<Real> y) const {
  FRAZIL_ASSERT(static_cast<Index>(x.size()) == n_cols_);
  FRAZIL_ASSERT(static_cast<Index>(y.size()) == n_rows_);
  for (Index r = 0; r < n_rows_; ++r) {
    Real s = 0.0;
    for (Index k = offsets_[r]; k < offsets_[r + 1]; ++k) s += values_[k] * x[cols_[k]];
    y[r] = s;
  }
}

Real CsrMatrix::residual(std::span<const Real> b, std::span<const Real> x,
                         std::span<Real> r) const {
  multiply(x, r);
  Real norm2 = 0.0;
  for (Index i = 0; i < n_rows_; ++i) {
    r[i] = b[i] - r[i];
    norm2 += r[i] * r[i];
  }
  return std::sqrt(norm2);
}

CsrMatrix TripletAssembler::build() const {
  std::vector<std::pair<Index, Index>> pattern;
  pattern.reserve(entries_.size());
  for (const auto& e : entries_) pattern.emplace_back(e.row, e.col);
  CsrMatrix m = CsrMatrix::from_pattern(n_rows_, n_cols_, std::move(pattern));
  auto values = m.values();
  for (const auto& e : entries_) values[static_cast<std::size_t>(m.find(e.row, e.col))] += e.value;
  return m;
}

}  // namespace frazil::linalg
