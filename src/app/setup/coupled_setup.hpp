#pragma once
// The whole set-up of a coupled case on any mesh (solver = "coupled" with [boundary.<patch>]
// tables; docs/notes/coupled-any-mesh.md), built from the resolved case before anything runs so
// that `frazil check` and `frazil run` find the same problems: the fluid's set-up (fluid_setup.hpp:
// mesh, [fluid], [time], boundary conditions, [initial], zones, fluid monitors), what each patch
// and filter zone does to the particles ([boundary.<patch>] particles, [zone.<name>] type filter),
// the injectors ([injector.<name>]), the particle and coupling models ([particles], [coupling])
// and the deposit monitors ([monitor.<name>] type deposit).
//
// The built-in channel without [boundary] tables is the filter case of runners/filter.cpp.

#include <string>
#include <vector>

#include "app/run_settings.hpp"
#include "app/setup/fluid_setup.hpp"
#include "core/resolved_config.hpp"
#include "coupling/coupling_params.hpp"
#include "coupling/injection.hpp"
#include "coupling/particle_boundaries.hpp"
#include "coupling/stall_monitor.hpp"
#include "particles/particle_system_config.hpp"

namespace frazil::app {

struct FilterZoneSetup {
  std::string name;          // the mesh's face zone
  Real cut_diameter = 0;     // sieve; 0: ideal (stops every particle)
  bool porous_jump = false;  // the medium's resistance is one of fluid.porous_zones
};

struct DepositMonitorSetup {
  std::string name;  // monitors/<name>.csv
  std::string zone;  // a filter zone
  std::int64_t every_steps = 1;
  std::vector<Real> size_classes;  // radius edges, m (the key, else default_size_classes)
};

struct PassageMonitorSetup {
  std::string name;  // monitors/<name>.csv
  std::string zone;  // a filter or valve zone
  std::int64_t every_steps = 1;
  std::vector<Real> size_classes;  // radius edges, m
};

struct CoupledSetup {
  FluidSetup fluid;  // fluid.params carry the coupling mode's choices
  // One per patch, then one per filter, then one per valve (a sieve: cut 0 while shut, infinite
  // while open; runners/coupled.cpp switches it with the valve).
  std::vector<coupling::ParticleRule> particle_rules;
  std::vector<FilterZoneSetup> filters;
  std::vector<coupling::InjectionParams> injectors;
  particles::ParticleSystemConfig particles;
  coupling::CouplingParams coupling;
  coupling::StallLimits stall;
  std::vector<DepositMonitorSetup> deposits;
  std::vector<PassageMonitorSetup> passages;
  // A point on the particles' side of the filters: the centroid of the first injector's patch.
  Vec3 upstream_point = Vec3::Zero();
  std::vector<std::string> warnings;  // for the summary (frazil check, the log)

  std::string summary() const;
};

// The size classes of the deposit and passage monitors without a size_classes key: 5 classes of
// equal width from the smallest r_min to the largest r_max of the injectors, one class about r
// (r (1 -+ 1e-6)) when they are equal; empty without injectors.
std::vector<Real> default_size_classes(const std::vector<coupling::InjectionParams>& injectors);

// A coupled case that describes its mesh's patches ([boundary.<patch>] tables) rather than the
// built-in filter channel.
bool is_coupled_case_on_any_mesh(const config::ResolvedConfig& config);

// Throws InputError (config::CaseError listing every problem it can find at once).
CoupledSetup build_coupled_setup(const config::ResolvedConfig& config, const RunSettings& run);

}  // namespace frazil::app
