#pragma once
// Fallback counters of the MLS solves (method.md §1.5). Kernels never log: they fill
// this struct and the caller (fluid set-up, coupling) logs it once per batch.
//
// Fallback chain per evaluation point:
//   Cholesky of M (reject if rcond < rcond_min or a pivot ≤ pivot_rel_min·trace M)
//   → QR of the weighted design matrix W^(1/2) P^T
//   → stencil enlarged by 50 % (operator builder only, it owns the kd-tree)
//   → degree lowered by one, repeatedly, down to 0 (Shepard)
//   → nearest-node value with zero derivatives (counted in n_nearest).

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "core/types.hpp"

namespace frazil::mls {

struct MlsStats {
  std::int64_t n_points = 0;          // evaluation points processed
  std::int64_t n_qr = 0;              // solves where Cholesky was rejected and QR accepted
  std::int64_t n_enlarged = 0;        // points whose stencil had to be enlarged
  std::int64_t n_degree_lowered = 0;  // points finally computed below the requested degree
  std::int64_t n_nearest = 0;         // points where every MLS solve failed
  Real min_rcond = std::numeric_limits<Real>::infinity();  // smallest accepted 1/cond(M)

  // True when no point needed more than the QR fallback.
  bool all_at_requested_degree() const {
    return n_enlarged == 0 && n_degree_lowered == 0 && n_nearest == 0;
  }

  void merge(const MlsStats& o) {
    n_points += o.n_points;
    n_qr += o.n_qr;
    n_enlarged += o.n_enlarged;
    n_degree_lowered += o.n_degree_lowered;
    n_nearest += o.n_nearest;
    min_rcond = std::min(min_rcond, o.min_rcond);
  }
};

// One line for the caller's log, e.g.
// "1000 points: 2 QR, 1 enlarged, 1 degree lowered, 0 nearest, min rcond 3.1e-06".
inline std::string describe(const MlsStats& s) {
  char rc[32];
  std::snprintf(rc, sizeof rc, "%.2g", s.min_rcond);
  return std::to_string(s.n_points) + " points: " + std::to_string(s.n_qr) + " QR, " +
         std::to_string(s.n_enlarged) + " enlarged, " + std::to_string(s.n_degree_lowered) +
         " degree lowered, " + std::to_string(s.n_nearest) + " nearest, min rcond " + rc;
}

}  // namespace frazil::mls
