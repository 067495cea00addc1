#pragma once
// Cubic spline kernel (the usual EFG/RKPM choice; method.md §1.3), q = s/d_m:
//
//   w(q) = 2/3 − 4q² + 4q³              0 ≤ q ≤ 1/2
//   w(q) = 4/3 − 4q + 4q² − (4/3)q³     1/2 < q ≤ 1
//   w(q) = 0                            q > 1
//
// C² at q = 1/2 and q = 1. With W(s) = w(s/d_m):
//   W'(s)/s = w'(q)/(q d²):   (−8 + 12q)/d²  on the inner piece (→ −8/d² at q = 0),
//                             −4(1 − q)²/(q d²) on the outer piece;
//   (W'' − W'/s)/s² = (w'' − w'/q)/(q² d⁴):  12/(q d⁴) inner (multiplies r r^T = O(q²),
//                             so its product → 0; returned as 0 at q = 0), and
//                             (8(1 − q) + 4(1 − q)²/q)/(q² d⁴) outer.
// Note w(0) = 2/3 (not normalised to 1: MLS shape functions do not depend on a
// constant factor of the weight).

#include "mls/kernel.hpp"

namespace frazil::mls {

class CubicSplineKernel {
 public:
  explicit CubicSplineKernel(Real support)
      : support_(support), inv_d_(1.0 / support), inv_d2_(inv_d_ * inv_d_) {}

  Real support() const { return support_; }

  RadialWeight operator()(Real s) const {
    const Real q = s * inv_d_;
    if (q > 1.0) return {};
    if (q <= 0.5) {
      const Real w = 2.0 / 3.0 - 4.0 * q * q + 4.0 * q * q * q;
      const Real g1 = (-8.0 + 12.0 * q) * inv_d2_;
      const Real g2 = q > 0.0 ? 12.0 / q * inv_d2_ * inv_d2_ : 0.0;
      return {w, g1, g2};
    }
    const Real u = 1.0 - q;
    const Real w = (4.0 / 3.0) * u * u * u;
    const Real g1 = -4.0 * u * u / q * inv_d2_;
    const Real g2 = (8.0 * u + 4.0 * u * u / q) / (q * q) * inv_d2_ * inv_d2_;
    return {w, g1, g2};
  }

 private:
  Real support_;
  Real inv_d_;
  Real inv_d2_;
};

}  // namespace frazil::mls
