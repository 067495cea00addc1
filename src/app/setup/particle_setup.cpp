#include "app/setup/particle_setup.hpp"

#include <fmt/format.h>

#include "coupling/coupling_modes.hpp"
#include "particles/contact/solver.hpp"
#include "particles/forces/body_forces.hpp"
#include "particles/forces/drag_law.hpp"

namespace frazil::app {

void apply_coupled_model_keys(const config::ResolvedConfig& cfg, const RunSettings& run,
                              fluid::FluidParams& fluid, particles::ParticleSystemConfig& particles,
                              coupling::CouplingParams& coupling) {
  const bool paper = cfg.get_string("coupling.mode") == "paper";
  if (paper) {
    coupling::use_paper_mode(coupling, fluid, particles);
  } else {
    coupling::use_consistent_mode(coupling, fluid, particles);
  }
  // After the mode, which sets its own default (auto: mapped in consistent, area in paper mode).
  const std::string alpha = cfg.get_string("coupling.closure_solid_fraction");
  if (alpha != "auto") coupling.map_2d_to_3d = alpha == "mapped";
  coupling.dilute_drag = coupling::dilute_drag_from_name(cfg.get_string("coupling.dilute_drag"));
  coupling.interpolation =
      coupling::interpolation_from_name(cfg.get_string("coupling.interpolation"));
  // The paper mode fixes its own drag law and leaves added mass out; a key set explicitly wins.
  auto given = [&](const char* key) {
    return cfg.entry(key).origin != config::Origin::default_value;
  };
  if (!paper || given("particles.drag"))
    particles.drag = particles::drag_law_from_name(cfg.get_string("particles.drag"));
  if (!paper || given("particles.added_mass"))
    particles.added_mass_coefficient = cfg.get_real("particles.added_mass");
  particles.buoyancy = particles::buoyancy_model_from_name(cfg.get_string("particles.buoyancy"));
  particles.solver = particles::contact::solver_from_name(cfg.get_string("particles.solver"));
  particles.tolerance_relative = cfg.get_real("particles.tolerance_relative");
  particles.gravity = run.physics.gravity;
}

void read_release_keys(const config::ValueTable& t, const std::string& prefix,
                       coupling::InjectionParams& p) {
  auto key = [&](const char* name) { return prefix + name; };
  p.ice_density = t.get_real(key("ice_density"));
  p.porosity = t.get_real(key("porosity"));
  p.r_min = t.get_real(key("r_min"));
  p.r_max = t.get_real(key("r_max"));
  if (!(p.r_min <= p.r_max))
    throw t.error_at(key("r_max"), fmt::format("must be >= {}", t.display_name(key("r_min"))));
  p.distribution =
      coupling::radius_distribution_from_name(t.get_string(key("radius_distribution")));
  auto given = [&](const std::string& k) {
    return t.entry(k).origin != config::Origin::default_value;
  };
  if (p.distribution == coupling::RadiusDistribution::log_normal) {
    p.log_normal_median = t.get_real(key("log_normal_median"));
    p.log_normal_sigma = t.get_real(key("log_normal_sigma"));
    // A law mostly outside [r_min, r_max] is not what the user meant: say where, before the run.
    const Real q = p.log_normal_fraction_in_range();
    if (!(q >= coupling::kMinLogNormalFractionInRange))
      throw t.error_at(
          given(key("log_normal_median")) ? key("log_normal_median") : key("radius_distribution"),
          fmt::format("the log-normal law (median {} m, sigma {}) has {:.3g} % of its mass in "
                      "[{}, {}] = [{}, {}] m; at least {} % is needed (radii are drawn from the "
                      "law truncated to that range)",
                      p.log_normal_median, p.log_normal_sigma, 100 * q,
                      t.display_name(key("r_min")), t.display_name(key("r_max")), p.r_min, p.r_max,
                      100 * coupling::kMinLogNormalFractionInRange));
  } else {
    for (const char* name : {"log_normal_median", "log_normal_sigma"})
      if (given(key(name)))
        throw t.error_at(key(name), fmt::format("is used only with {} = \"log_normal\"",
                                                t.display_name(key("radius_distribution"))));
  }
  if (t.has(key("stop_time"))) p.stop_time = t.get_real(key("stop_time"));
}

coupling::StallLimits read_stall_limits(const config::ResolvedConfig& cfg,
                                        const fluid::FluidParams& fluid) {
  coupling::StallLimits s;
  s.steps = static_cast<int>(cfg.get_int("coupling.stall_steps"));
  s.residual_factor = cfg.get_real("coupling.stall_residual_factor");
  s.max_outer_iterations = fluid.max_outer_iterations;
  s.outer_tolerance = fluid.outer_tolerance;
  return s;
}

}  // namespace frazil::app
