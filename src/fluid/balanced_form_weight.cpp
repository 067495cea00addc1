#include "fluid/balanced_form_weight.hpp"

#include <algorithm>
#include <cmath>

namespace frazil::fluid {

std::vector<Real> balanced_form_weight(const mesh::Mesh& mesh, const MomentumSystem& sys,
                                       std::span<const Real> source_implicit) {
  const Index nc = mesh.n_cells();
  const bool porous = sys.porous_sink.size() == static_cast<std::size_t>(nc);
  std::vector<Real> sigma(static_cast<std::size_t>(nc), 0.0);
  for (Index c = 0; c < nc; ++c) {
    const Real s = (porous ? sys.porous_sink[c] : 0.0) +
                   mesh.cell_volume(c) * source_implicit[static_cast<std::size_t>(c)] / sys.alpha;
    sigma[static_cast<std::size_t>(c)] = std::clamp(s / sys.a_tilde[c], 0.0, 1.0);
  }
  std::vector<Real> most = sigma;
  for (Index f = 0; f < mesh.n_internal_faces(); ++f) {
    const auto P = static_cast<std::size_t>(mesh.owner(f));
    const auto N = static_cast<std::size_t>(mesh.neighbour(f));
    most[P] = std::max(most[P], sigma[N]);
    most[N] = std::max(most[N], sigma[P]);
  }
  for (Real& w : most) w = std::pow(1.0 - w, kBalancedFormExponent);
  return most;
}

}  // namespace frazil::fluid
