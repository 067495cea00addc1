#include "coupling/coupling_modes.hpp"

namespace frazil::coupling {

void use_paper_mode(CouplingParams& coupling, fluid::FluidParams& fluid,
                    particles::ParticleSystemConfig& particles) {
  coupling.mode = CouplingMode::paper;
  coupling.map_2d_to_3d = false;
  coupling.fluid_viscosity = MixtureViscosityModel::paper;
  coupling.ergun_inertial = true;
  fluid.porous_viscosity = "mixture";
  particles.drag = particles::DragLaw::paper;
  particles.paper_cd_cap = true;
  particles.added_mass_coefficient = 0;
}

void use_consistent_mode(CouplingParams& coupling, fluid::FluidParams& fluid,
                         particles::ParticleSystemConfig& particles) {
  coupling.mode = CouplingMode::consistent;
  coupling.map_2d_to_3d = true;
  coupling.fluid_viscosity = MixtureViscosityModel::none;
  fluid.porous_viscosity = "fluid";
  particles.drag = particles::DragLaw::schiller_naumann;
  particles.added_mass_coefficient = kSphereAddedMass;
}

}  // namespace frazil::coupling
