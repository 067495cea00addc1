#pragma once
// Non-drag, non-contact forces and the inertia (method.md §3.1, §3.3):
//   archimedes:         F = (m - rho_C V) g                  (the paper's "buoyancy")
//   pressure_gradient:  F = m g - V grad p                    (grad p from the flow provider)
// with V = 4/3 pi r^3 (spheres for dynamics, also in 2D, §4.2). Added (virtual) mass option:
// m_eff = m + C_A rho_C V in the inertia only (not in the weight); the fluid-acceleration
// part of the added-mass force (C_A rho_C V Du/Dt) is not included (zero in steady flow).

#include <span>
#include <string_view>

#include "particles/fluid_provider.hpp"

namespace frazil::particles {

enum class BuoyancyModel { archimedes, pressure_gradient };
BuoyancyModel buoyancy_model_from_name(std::string_view name);  // InputError if unknown

void body_forces(BuoyancyModel model, const Vec3& gravity, Real rho_fluid,
                 std::span<const Real> radius, std::span<const Real> mass,
                 std::span<const FluidSample> fluid, std::span<Vec3> force);

// m_eff[p] = m[p] + c_added * rho_C V_p (c_added = 0: no added mass).
void effective_masses(Real c_added, Real rho_fluid, std::span<const Real> radius,
                      std::span<const Real> mass, std::span<Real> m_eff);

}  // namespace frazil::particles
