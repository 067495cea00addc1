#pragma once
// The particle and coupling models of a coupled case, from [coupling] and [particles], for the
// built-in filter case (runners/filter.cpp) and cases on any mesh (setup/coupled_setup.hpp)
// alike: the coupling mode first (coupling/coupling_modes.hpp sets its defaults in the three
// models), then the keys, a key set explicitly winning over the mode's choice.

#include <string>

#include "app/run_settings.hpp"
#include "core/resolved_config.hpp"
#include "coupling/coupling_params.hpp"
#include "coupling/injection.hpp"
#include "coupling/stall_monitor.hpp"
#include "fluid/fluid_params.hpp"
#include "particles/particle_system_config.hpp"

namespace frazil::app {

void apply_coupled_model_keys(const config::ResolvedConfig& cfg, const RunSettings& run,
                              fluid::FluidParams& fluid, particles::ParticleSystemConfig& particles,
                              coupling::CouplingParams& coupling);

// The keys of a release of particles (schema/release_keys.hpp): ice, radii, stop time, from
// [injection] (prefix "injection.") or an [injector.<name>] table (prefix ""). Errors name the
// key: r_max < r_min, a log-normal law mostly outside [r_min, r_max], log-normal keys given with
// uniform radii.
void read_release_keys(const config::ValueTable& table, const std::string& prefix,
                       coupling::InjectionParams& p);

// coupling.stall_steps and coupling.stall_residual_factor, with the fluid's cap and tolerance.
coupling::StallLimits read_stall_limits(const config::ResolvedConfig& cfg,
                                        const fluid::FluidParams& fluid);

}  // namespace frazil::app
