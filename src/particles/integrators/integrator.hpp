#pragma once
// Integrator selection by name (`explicit`, `exponential`) and the batch a priori step over
// all free particles (captured ones get v^ = 0 and an infinite contact mass, i.e. 0 inverse).

#include <span>
#include <string_view>

#include "particles/fluid_provider.hpp"
#include "particles/particle_store.hpp"

namespace frazil::particles {

enum class Integrator { explicit_euler, exponential };
Integrator integrator_from_name(std::string_view name);  // "explicit" | "exponential"
std::string_view integrator_name(Integrator integrator);

struct APrioriArrays {
  std::span<Vec3> v_hat;
  std::span<Vec3> drag_impulse;
  std::span<Real> inv_contact_mass;  // 1/m~, 0 for captured (fixed) particles
};

void a_priori_velocities(Integrator integrator, Real dt, std::span<const Vec3> velocity,
                         std::span<const ParticleState> state, std::span<const FluidSample> fluid,
                         std::span<const Vec3> f_other, std::span<const Real> k,
                         std::span<const Real> m_eff, int dim, const APrioriArrays& out);

}  // namespace frazil::particles
