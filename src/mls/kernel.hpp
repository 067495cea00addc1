#pragma once
// MLS weight kernels: common types and the selection by name (method.md §1.3).
//
// A radial kernel W(s), s = |x_j − x|, is described at one distance by
//   w  = W(s),
//   g1 = W'(s)/s                         (finite at s = 0, closed form per kernel),
//   g2 = (W''(s) − W'(s)/s) / s²         (multiplies r r^T, which vanishes at s = 0).
// With r = x_j − x (x the evaluation point) the derivatives w.r.t. x are
//   ∂W/∂x_k       = −g1 r_k,
//   ∂²W/∂x_k∂x_l  =  g2 r_k r_l + g1 δ_kl.
// Support radius d_m and shape width c are fixed per stencil (computed once from the
// owner point x_I), so they are not differentiated.
//
// Kernels are pure value types; choose one per batch (architecture.md: one name,
// one file, one test): "exponential" (kernel_exponential.hpp), "cubic_spline"
// (kernel_cubic_spline.hpp) or "exponential_tensor" (kernel_tensor_product.hpp).

#include <string>
#include <string_view>

#include "core/types.hpp"

namespace frazil::mls {

struct RadialWeight {
  Real w = 0.0;
  Real g1 = 0.0;
  Real g2 = 0.0;
};

enum class KernelKind { exponential, cubic_spline, exponential_tensor };

// Kernel parameters (method.md §1.3). Support d_m = dilation · max_j |x_j − x_I|.
struct KernelParams {
  KernelKind kind = KernelKind::exponential;
  Real dilation = 2.0;  // k_m [-], > 1 so the farthest stencil node keeps a non-zero weight
  Real kappa = 3.0;     // κ = d_m / c [-], exponential kernels only; larger = more local
};

// "exponential" | "cubic_spline" | "exponential_tensor"; anything else throws InputError listing
// the valid names.
KernelKind parse_kernel_kind(std::string_view name);
std::string kernel_name(KernelKind kind);

// Throws InputError if dilation ≤ 1 or kappa ≤ 0 (names the offending value).
void validate(const KernelParams& params);

}  // namespace frazil::mls
