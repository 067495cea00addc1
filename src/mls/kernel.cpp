#include "mls/kernel.hpp"

#include <cmath>

#include "core/error.hpp"

namespace frazil::mls {

KernelKind parse_kernel_kind(std::string_view name) {
  if (name == "exponential") return KernelKind::exponential;
  if (name == "cubic_spline") return KernelKind::cubic_spline;
  if (name == "exponential_tensor") return KernelKind::exponential_tensor;
  throw InputError("mls: unknown kernel '" + std::string(name) +
                   "' (valid: exponential, cubic_spline, exponential_tensor)");
}

std::string kernel_name(KernelKind kind) {
  switch (kind) {
    case KernelKind::exponential:
      return "exponential";
    case KernelKind::cubic_spline:
      return "cubic_spline";
    case KernelKind::exponential_tensor:
      return "exponential_tensor";
  }
  return "?";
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
