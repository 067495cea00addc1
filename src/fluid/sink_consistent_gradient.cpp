#include "fluid/sink_consistent_gradient.hpp"

namespace frazil::fluid {

std::vector<Real> sink_consistent_scale(const LeastSquaresGradient& op,
                                        std::span<const Real> a_tilde,
                                        std::span<const Real> porous_sink) {
  const auto off = op.stencil_offset();
  const auto src = op.stencil_source();
  std::vector<Real> theta;
  if (porous_sink.size() != a_tilde.size() || off.size() != a_tilde.size() + 1) return theta;
  for (std::size_t c = 0; c + 1 < off.size(); ++c) {
    const Real sp = porous_sink[c];
    for (Index k = off[c]; k < off[c + 1]; ++k) {
      const Index n = src[k];
      if (n < 0 || porous_sink[n] == sp) continue;
      const Real b = 0.5 * ((a_tilde[c] - sp) + (a_tilde[n] - porous_sink[n]));
      const Real ap = b + sp, an = b + porous_sink[n];
      if (theta.empty()) theta.assign(src.size(), 1.0);  // allocated only at the first jump
      theta[k] = 2.0 * ap / (ap + an);
    }
  }
  return theta;
}

}  // namespace frazil::fluid
