#include "particles/forces/body_forces.hpp"

#include "particles/parallel.hpp"

#include <string>

#include "core/error.hpp"
#include "particles/particle_store.hpp"

namespace frazil::particles {

BuoyancyModel buoyancy_model_from_name(std::string_view name) {
  if (name == "archimedes") return BuoyancyModel::archimedes;
  if (name == "pressure_gradient") return BuoyancyModel::pressure_gradient;
  throw InputError("unknown buoyancy model '" + std::string(name) +
                   "'; valid: archimedes, pressure_gradient");
}

void body_forces(BuoyancyModel model, const Vec3& gravity, Real rho_fluid,
                 std::span<const Real> radius, std::span<const Real> mass,
                 std::span<const FluidSample> fluid, std::span<Vec3> force) {
  const auto n = static_cast<std::ptrdiff_t>(radius.size());
  if (model == BuoyancyModel::archimedes) {
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::ptrdiff_t p = 0; p < n; ++p)
      force[p] = (mass[p] - rho_fluid * sphere_volume(radius[p])) * gravity;
  } else {
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::ptrdiff_t p = 0; p < n; ++p)
      force[p] = mass[p] * gravity - sphere_volume(radius[p]) * fluid[p].pressure_gradient;
  }
}

void effective_masses(Real c_added, Real rho_fluid, std::span<const Real> radius,
                      std::span<const Real> mass, std::span<Real> m_eff) {
  const auto n = static_cast<std::ptrdiff_t>(radius.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t p = 0; p < n; ++p)
    m_eff[p] = mass[p] + c_added * rho_fluid * sphere_volume(radius[p]);
}

}  // namespace frazil::particles
