#pragma once
// Truncated, shifted Gaussian ("exponential") kernel of the FV-MLS papers
// (method.md §1.3; form from Cueto-Felgueroso et al. 2007 [L], defaults [R]):
//
//   W(s) = [exp(−(s/c)²) − exp(−(d_m/c)²)] / [1 − exp(−(d_m/c)²)]   for s ≤ d_m, else 0,
//   c = d_m / κ.
//
// W(0) = 1, W(d_m) = 0. With e = exp(−(s/c)²) and A = 1/(1 − exp(−κ²)):
//   W'(s)/s              = −(2/c²) A e          (closed form, no 0/0 at s = 0)
//   (W'' − W'/s)/s²      =  (4/c⁴) A e
// Units: s and d_m in the same length unit (the MLS code uses scaled units, §1.2).

#include <cmath>

#include "mls/kernel.hpp"

namespace frazil::mls {

class ExponentialKernel {
 public:
  // support: d_m > 0; kappa: κ > 0.
  ExponentialKernel(Real support, Real kappa)
      : support_(support),
        inv_c2_(kappa * kappa / (support * support)),
        shift_(std::exp(-kappa * kappa)),
        scale_(1.0 / (1.0 - shift_)) {}

  Real support() const { return support_; }

  RadialWeight operator()(Real s) const {
    if (s > support_) return {};
    const Real e = std::exp(-s * s * inv_c2_);
    const Real ae = scale_ * e;
    return {scale_ * (e - shift_), -2.0 * inv_c2_ * ae, 4.0 * inv_c2_ * inv_c2_ * ae};
  }

 private:
  Real support_;
  Real inv_c2_;
  Real shift_;
  Real scale_;
};

}  // namespace frazil::mls
