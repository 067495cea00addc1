#include "particles/integrators/integrator.hpp"

#include "particles/parallel.hpp"

#include <string>

#include "core/error.hpp"
#include "particles/integrators/explicit_step.hpp"
#include "particles/integrators/exponential_step.hpp"

namespace frazil::particles {

Integrator integrator_from_name(std::string_view name) {
  if (name == "explicit") return Integrator::explicit_euler;
  if (name == "exponential") return Integrator::exponential;
  throw InputError("unknown particle integrator '" + std::string(name) +
                   "'; valid: explicit, exponential");
}

std::string_view integrator_name(Integrator integrator) {
  return integrator == Integrator::explicit_euler ? "explicit" : "exponential";
}

namespace {
template <class Step>
void run(Step step, Real dt, std::span<const Vec3> velocity, std::span<const ParticleState> state,
         std::span<const FluidSample> fluid, std::span<const Vec3> f_other, std::span<const Real> k,
         std::span<const Real> m_eff, int dim, const APrioriArrays& out) {
  const auto n = static_cast<std::ptrdiff_t>(velocity.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    if (state[p] != ParticleState::free) {
      out.v_hat[p].setZero();
      out.drag_impulse[p].setZero();
      out.inv_contact_mass[p] = 0;
      continue;
    }
    APrioriInput in;
    in.v = velocity[p];
    in.u = fluid[p].velocity;
    in.f_other = f_other[p];
    in.k = k[p];
    in.m_eff = m_eff[p];
    in.dt = dt;
    APrioriOutput o = step(in);
    if (dim == 2) {
      o.v_hat.z() = 0;
      o.drag_impulse.z() = 0;
    }
    out.v_hat[p] = o.v_hat;
    out.drag_impulse[p] = o.drag_impulse;
    out.inv_contact_mass[p] = 1 / o.m_contact;
  }
}
}  // namespace

void a_priori_velocities(Integrator integrator, Real dt, std::span<const Vec3> velocity,
                         std::span<const ParticleState> state, std::span<const FluidSample> fluid,
                         std::span<const Vec3> f_other, std::span<const Real> k,
                         std::span<const Real> m_eff, int dim, const APrioriArrays& out) {
  if (integrator == Integrator::explicit_euler)
    run(explicit_step, dt, velocity, state, fluid, f_other, k, m_eff, dim, out);
  else
    run(exponential_step, dt, velocity, state, fluid, f_other, k, m_eff, dim, out);
}

}  // namespace frazil::particles
