#include "coupling/coupled_fluid_provider.hpp"

namespace frazil::coupling {

particles::FluidSample CoupledFluidProvider::at(const Vec3& x, Index host_cell) const {
  particles::FluidSample s;
  Index h = host_cell;
  if (h == kInvalidIndex || !locator_->contains(h, x)) h = locator_->locate_from(x, h);
  s.viscosity = mu_;
  if (h == kInvalidIndex) return s;
  s.velocity = interp_->at(x, h);
  if (!grad_p_.empty()) s.pressure_gradient = grad_p_[static_cast<std::size_t>(h)];
  if (!alpha_.empty()) s.solid_fraction = alpha_[static_cast<std::size_t>(h)];
  return s;
}

void CoupledFluidProvider::sample(std::span<const Vec3> x, std::span<const Index> host,
                                  std::span<particles::FluidSample> out) const {
  if (x.data() == cached_x_ && x.size() == cache_.size()) {
    for (std::size_t p = 0; p < x.size(); ++p) out[p] = cache_[p];
    return;
  }
  for (std::size_t p = 0; p < x.size(); ++p)
    out[p] = at(x[p], host.empty() ? kInvalidIndex : host[p]);
}

}  // namespace frazil::coupling
