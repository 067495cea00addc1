#include "mls/kernel.hpp"

#include <cmath>

#include "core/error.hpp"

namespace frazil::mls {

KernelKind parse_kernel_kind(std::string_view name) {
  if (name == "exponential") return KernelKind::exponential;
  if (name == "cubic_spline") return KernelKind::cubic_spline;
  throw InputError("mls: unknown kernel '" + std::string(name) +
                   "' (valid: exponential, cubic_spline)");
}

std::string kernel_name(KernelKind kind) {
  return kind == KernelKind::exponential ? "exponential" : "cubic_spline";
}

void validate(const KernelParams& params) {
  if (!(params.dilation > 1.0) || !std::isfinite(params.dilation)) {
    throw InputError("mls: kernel dilation k_m must be > 1, got " +
                     std::to_string(params.dilation));
  }
  if (!(params.kappa > 0.0) || !std::isfinite(params.kappa)) {
    throw InputError("mls: kernel shape parameter kappa must be > 0, got " +
                     std::to_string(params.kappa));
  }
}

}  // namespace frazil::mls
