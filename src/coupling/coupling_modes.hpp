#pragma once
// The two coupling modes (coupling_params.hpp, method.md §4.5) set models in three places: the
// coupling, the particles' drag and added mass, and the viscosity the fluid's porous sink uses.
// These functions set all three, for the filter case and for cases on any mesh alike.

#include "coupling/coupling_params.hpp"
#include "fluid/fluid_params.hpp"
#include "particles/particle_system_config.hpp"

namespace frazil::coupling {

// The added-mass coefficient of the consistent mode: a sphere's C_A (method.md §3.1), +46 %
// inertia for ice in fuel.
inline constexpr Real kSphereAddedMass = 0.5;

// Marechal et al. 2014: mixture viscosity, Carman-Kozeny/Ergun sink, the paper's drag law
// capped, no added mass (the paper leaves the virtual-mass force out, §3.1.1).
void use_paper_mode(CouplingParams& coupling, fluid::FluidParams& fluid,
                    particles::ParticleSystemConfig& particles);
// One blended drag closure, the 2D solid fraction mapped to 3D, Schiller-Naumann drag for the
// particles in flight, a sphere's added mass.
void use_consistent_mode(CouplingParams& coupling, fluid::FluidParams& fluid,
                         particles::ParticleSystemConfig& particles);

}  // namespace frazil::coupling
