#pragma once
// Tensor-product form of the exponential kernel (method.md §1.3, "a tensor-product
// form W(x)·W(y)(·W(z)) with one d_m per direction is also common in the MLS
// literature"):
//
//   W(r) = Π_k W₁(|r_k|; d_k),   r = x_j − x,   d_k = k_m · max_j |x_j,k − x_I,k|,
//
// with W₁ the 1D truncated shifted Gaussian of kernel_exponential.hpp (c_k = d_k/κ).
// Derivatives w.r.t. x, with a_k = W₁(|r_k|), b_k = ∂a_k/∂x_k = −g1_k r_k,
// e_k = ∂²a_k/∂x_k² = g2_k r_k² + g1_k (1D case of the radial formulas):
//   ∂W/∂x_k = b_k Π_{i≠k} a_i,    ∂²W/∂x_k² = e_k Π_{i≠k} a_i,
//   ∂²W/∂x_k∂x_l = b_k b_l Π_{i≠k,l} a_i  (k ≠ l).
// Selected by the name "exponential_tensor". Directions with zero stencil extent get
// d_k = k_m · 1e-6 (the moment matrix is then singular anyway and the fallback acts).

#include <array>

#include "core/types.hpp"
#include "mls/kernel_exponential.hpp"

namespace frazil::mls {

class TensorProductKernel {
 public:
  // support: d_k per direction (only the first dim are used); kappa: κ.
  TensorProductKernel(int dim, const Vec3& support, Real kappa)
      : dim_(dim),
        k_{ExponentialKernel(support[0], kappa), ExponentialKernel(support[1], kappa),
           ExponentialKernel(dim == 3 ? support[2] : 1.0, kappa)} {}

  // Value, gradient and full Hessian w.r.t. x for r = x_j − x.
  void operator()(const Vec3& r, Real& w, Vec3& grad, Mat3& hess) const {
    Real a[3] = {1.0, 1.0, 1.0}, b[3] = {0.0, 0.0, 0.0}, e[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < dim_; ++k) {
      const Real t = r[k];
      const RadialWeight rw = k_[k](t < 0 ? -t : t);
      a[k] = rw.w;
      b[k] = -rw.g1 * t;
      e[k] = rw.g2 * t * t + rw.g1;
    }
    w = a[0] * a[1] * a[2];
    grad.setZero();
    hess.setZero();
    for (int k = 0; k < dim_; ++k) {
      Real others = 1.0;
      for (int i = 0; i < dim_; ++i) others *= i == k ? 1.0 : a[i];
      grad[k] = b[k] * others;
      hess(k, k) = e[k] * others;
      for (int l = k + 1; l < dim_; ++l) {
        Real rest = 1.0;
        for (int i = 0; i < dim_; ++i) rest *= (i == k || i == l) ? 1.0 : a[i];
        hess(k, l) = hess(l, k) = b[k] * b[l] * rest;
      }
    }
  }

 private:
  int dim_;
  std::array<ExponentialKernel, 3> k_;
};

}  // namespace frazil::mls
