// Grid-line helpers for the structured generators (see grid_lines.hpp).

#include "mesh/generators/grid_lines.hpp"

#include <cmath>

#include "core/error.hpp"

namespace frazil::mesh::detail {

std::vector<Real> graded_line(Real lo, Real hi, Index n, Real ratio) {
  std::vector<Real> x(static_cast<std::size_t>(n) + 1);
  const Real q = n > 1 ? std::pow(ratio, 1.0 / static_cast<Real>(n - 1)) : 1.0;
  Real sum = 0.0;
  Real h = 1.0;
  for (Index i = 0; i < n; ++i, h *= q) sum += h;
  const Real h0 = (hi - lo) / sum;
  x[0] = lo;
  h = h0;
  for (Index i = 1; i < n; ++i, h *= q) x[i] = x[i - 1] + h;
  x[n] = hi;
  return x;
}

Index snap_to_interior_line(Real x, Real lo, Real hi, Index n, const std::string& what) {
  if (!(x > lo && x < hi)) {
    throw InputError(what + " = " + std::to_string(x) + " must lie strictly inside (" +
                     std::to_string(lo) + ", " + std::to_string(hi) + ")");
  }
  if (n < 2) throw InputError(what + ": needs at least 2 cells along x to place a filter");
  const Real t = (x - lo) / (hi - lo) * static_cast<Real>(n);
  Index i = static_cast<Index>(std::lround(t));
  if (i < 1) i = 1;
  if (i > n - 1) i = n - 1;
  return i;
}

}  // namespace frazil::mesh::detail
