#include "particles/analytic_fluid.hpp"

#include "particles/parallel.hpp"

namespace frazil::particles {

void FluidProvider::sample(std::span<const Vec3> x, std::span<const Index> host,
                           std::span<FluidSample> out) const {
  const bool has_host = host.size() == x.size();
#pragma omp parallel for schedule(static) if (static_cast <std::ptrdiff_t>(x.size()) > kParallelMin)
  for (std::size_t k = 0; k < x.size(); ++k) out[k] = at(x[k], has_host ? host[k] : kInvalidIndex);
}

FluidSample AnalyticFluid::at(const Vec3& x, Index /*host_cell*/) const {
  FluidSample s;
  switch (p_.flow) {
    case AnalyticFlow::quiescent:
      s.velocity.setZero();
      break;
    case AnalyticFlow::uniform:
      s.velocity = p_.velocity;
      break;
    case AnalyticFlow::linear_shear:
      s.velocity = Vec3(p_.shear_rate * x.y(), 0, 0);
      break;
  }
  s.pressure_gradient = p_.density * p_.gravity + p_.extra_pressure_gradient;
  s.solid_fraction = p_.solid_fraction;
  s.viscosity = p_.viscosity;
  return s;
}

}  // namespace frazil::particles
