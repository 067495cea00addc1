#pragma once
// The FluidProvider the particle module reads (particles/fluid_provider.hpp), filled by the
// coupled step (method.md §4.3, §4.8 step 3): per particle, in store order, the fluid velocity
// interpolated at the particle (interpolation.hpp), the pressure gradient of the host cell
// plus the hydrostatic part rho_C g (the fluid solver works with the dynamic pressure), the
// closure solid fraction seen by the particle, and the viscosity its drag law must use (mu_C,
// or in consistent mode the adapter viscosity of drag_adapter.hpp).
//
// sample() returns the cached per-particle values when it is called for the store it was
// filled for (same positions array and size); otherwise, and in at(), it evaluates from the
// cell fields (host-cell values, no per-particle viscosity).

#include <span>
#include <vector>

#include "coupling/interpolation.hpp"
#include "mesh/point_locator.hpp"
#include "particles/fluid_provider.hpp"

namespace frazil::coupling {

class CoupledFluidProvider : public particles::FluidProvider {
 public:
  CoupledFluidProvider(const mesh::PointLocator& locator, const VelocityInterpolator& interp,
                       Real density, Real viscosity)
      : locator_(&locator), interp_(&interp), rho_(density), mu_(viscosity) {}

  Real density() const override { return rho_; }
  particles::FluidSample at(const Vec3& x, Index host_cell) const override;
  void sample(std::span<const Vec3> x, std::span<const Index> host,
              std::span<particles::FluidSample> out) const override;

  // Cell fields used by at(): pressure gradient incl. hydrostatic part, closure alpha.
  void set_cell_fields(std::span<const Vec3> grad_p_total, std::span<const Real> alpha_closure) {
    grad_p_ = grad_p_total;
    alpha_ = alpha_closure;
  }
  // Per-particle cache for the positions array `x` (store order).
  std::vector<particles::FluidSample>& cache_for(std::span<const Vec3> x) {
    cached_x_ = x.data();
    cache_.resize(x.size());
    return cache_;
  }

 private:
  const mesh::PointLocator* locator_;
  const VelocityInterpolator* interp_;
  Real rho_, mu_;
  std::span<const Vec3> grad_p_;
  std::span<const Real> alpha_;
  const Vec3* cached_x_ = nullptr;
  std::vector<particles::FluidSample> cache_;
};

}  // namespace frazil::coupling
