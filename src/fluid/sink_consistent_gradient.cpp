#include "fluid/sink_consistent_gradient.hpp"

namespace frazil::fluid {

std::vector<Real> sink_consistent_scale(const LeastSquaresGradient& op,
                                        std::span<const Real> a_tilde,
                                        std::span<const Real> porous_sink) {
  const auto off = op.stencil_offset();
  const auto alt = op.alternate_offset();
  const auto src = op.stencil_source();
  std::vector<Real> theta;
  if (porous_sink.size() != a_tilde.size() || off.size() != a_tilde.size() + 1) return theta;
  auto scale_entries = [&](std::size_t c, Index begin, Index end) {
    const Real sp = porous_sink[c];
    for (Index k = begin; k < end; ++k) {
      const Index n = src[k];
      if (n < 0 || porous_sink[n] == sp) continue;
      const Real b = 0.5 * ((a_tilde[c] - sp) + (a_tilde[n] - porous_sink[n]));
      const Real ap = b + sp, an = b + porous_sink[n];
      if (theta.empty()) theta.assign(src.size(), 1.0);  // allocated only at the first jump
      theta[k] = 2.0 * ap / (ap + an);
    }
  };
  for (std::size_t c = 0; c + 1 < off.size(); ++c) {
    scale_entries(c, off[c], off[c + 1]);
    scale_entries(c, alt[c], alt[c + 1]);  // the one-ring fit a two-ring cell takes at a jump
  }
  return theta;
}

}  // namespace frazil::fluid
