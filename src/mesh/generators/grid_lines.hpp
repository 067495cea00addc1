#pragma once
// Grid-line helpers shared by the structured generators (channel_2d.cpp, box_3d.cpp).

#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace frazil::mesh::detail {

// n + 1 coordinates from lo to hi. ratio = last cell size / first cell size (geometric
// progression, blockMesh simpleGrading); ratio 1 gives uniform spacing. Endpoints are exact.
std::vector<Real> graded_line(Real lo, Real hi, Index n, Real ratio);

// Index of the interior grid line x = lo + i (hi - lo) / n nearest to x (1 <= i <= n - 1);
// InputError naming `what` if x lies outside (lo, hi) or n < 2.
Index snap_to_interior_line(Real x, Real lo, Real hi, Index n, const std::string& what);

}  // namespace frazil::mesh::detail
