// case.kind = "filter": the paper's filter-clogging case (src/coupling/filter_case.hpp), the
// job `make demo` runs. Reads [mesh], [fluid], [particles], [injection], [coupling] into
// coupling::FilterCaseParams, runs it with a progress bar, writes VTK at every
// `output.every_steps` steps and at the figure times, the figure data at the figure times,
// and draws the figures at the end (render/run_figures.hpp).
#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "app/runner_registry.hpp"
#include "app/runners/snapshot_output.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "coupling/filter_case.hpp"
#include "particles/contact/solver.hpp"
#include "particles/forces/body_forces.hpp"
#include "particles/forces/drag_law.hpp"
#include "render/run_figures.hpp"

namespace frazil::app {

namespace {

long step_count(const TimeSettings& time) {
  if (time.steps) return static_cast<long>(*time.steps);
  return std::max(1L, std::lround(*time.end_time / time.dt));
}

coupling::FilterCaseParams read_filter_params(const config::ResolvedConfig& cfg,
                                              const RunSettings& run) {
  coupling::FilterCaseParams p;
  p.name = run.case_info.name;
  p.length = cfg.get_real("mesh.length");
  p.height = cfg.get_real("mesh.height");
  p.filter_x = cfg.get_real("mesh.filter_x");
  if (!(p.filter_x < p.length))
    throw cfg.error_at("mesh.filter_x", "the filter must lie inside the channel (< mesh.length)");
  p.nx = static_cast<Index>(cfg.get_int("mesh.nx"));
  p.ny = static_cast<Index>(cfg.get_int("mesh.ny"));

  if (cfg.get_string("coupling.mode") == "paper") p.use_paper_mode();
  p.inlet_velocity = cfg.get_real("fluid.inlet_velocity");
  p.fluid.density = cfg.get_real("fluid.density");
  p.fluid.viscosity = cfg.get_real("fluid.viscosity");
  p.fluid.max_outer_iterations = static_cast<int>(cfg.get_int("fluid.max_outer_iterations"));
  p.fluid.outer_tolerance = cfg.get_real("fluid.outer_tolerance");
  p.fluid.relax_velocity = cfg.get_real("fluid.relax_velocity");
  p.fluid.relax_pressure = cfg.get_real("fluid.relax_pressure");

  // The paper mode fixes its own drag law; a drag key set explicitly still wins.
  if (cfg.get_string("coupling.mode") != "paper" ||
      cfg.entry("particles.drag").origin != config::Origin::default_value)
    p.particles.drag = particles::drag_law_from_name(cfg.get_string("particles.drag"));
  p.particles.buoyancy = particles::buoyancy_model_from_name(cfg.get_string("particles.buoyancy"));
  p.particles.solver = particles::contact::solver_from_name(cfg.get_string("particles.solver"));
  p.particles.tolerance_relative = cfg.get_real("particles.tolerance_relative");
  p.particles.gravity = run.physics.gravity;

  p.injection.concentration_ppm = cfg.get_real("injection.concentration_ppm");
  p.injection.ice_density = cfg.get_real("injection.ice_density");
  p.injection.porosity = cfg.get_real("injection.porosity");
  p.injection.r_min = cfg.get_real("injection.r_min");
  p.injection.r_max = cfg.get_real("injection.r_max");
  if (!(p.injection.r_min <= p.injection.r_max))
    throw cfg.error_at("injection.r_max", "must be >= injection.r_min");
  p.injection.seed = static_cast<std::uint64_t>(cfg.get_int("injection.seed"));
  if (cfg.has("injection.stop_time")) p.injection.stop_time = cfg.get_real("injection.stop_time");

  p.dt = run.time.dt;
  p.steps = step_count(run.time);
  return p;
}

// VTK every output.every_steps steps and at the figure times; figure data at the figure times.
std::vector<Real> snapshot_times(const RunSettings& run, long steps) {
  std::vector<Real> times = run.output.figure_times;
  for (long n = run.output.every_steps; n <= steps; n += run.output.every_steps)
    times.push_back(static_cast<Real>(n) * run.time.dt);
  std::sort(times.begin(), times.end());
  const Real eps = 0.5 * run.time.dt;
  times.erase(std::unique(times.begin(), times.end(),
                          [eps](Real a, Real b) { return std::abs(a - b) <= eps; }),
              times.end());
  return times;
}

bool is_figure_time(const RunSettings& run, Real t) {
  return std::any_of(run.output.figure_times.begin(), run.output.figure_times.end(),
                     [&](Real f) { return std::abs(f - t) <= 0.5 * run.time.dt; });
}

}  // namespace

void run_filter(RunContext& context) {
  const RunSettings& run = context.settings;
  coupling::FilterCaseParams params = read_filter_params(context.config, run);
  params.snapshot_times = snapshot_times(run, params.steps);
  params.validate();

  SnapshotOutput output(context.results);
  ProgressBar progress;
  long warnings = 0;
  coupling::FilterCallbacks callbacks;
  const Real end_time = static_cast<Real>(params.steps) * params.dt;
  callbacks.on_snapshot = [&](const coupling::FilterSnapshot& s) {
    const bool last = std::abs(s.time - end_time) <= 0.5 * params.dt;
    if (run.output.vtk) output.write_vtk(s);
    if (run.output.figures && (is_figure_time(run, s.time) || last)) output.write_figure_data(s);
  };
  callbacks.on_step = [&](const coupling::FilterMonitors& m) {
    const auto step = std::lround(m.time / params.dt);
    progress.update(step, static_cast<double>(step) / static_cast<double>(params.steps));
  };
  callbacks.on_warning = [&](const std::string& message) {
    if (warnings++ < 10) spdlog::warn("{}", message);
  };

  const coupling::FilterCaseResult result =
      coupling::run_filter_case(params, context.results, callbacks);
  progress.finish();
  for (const PhaseTime& phase : result.phases) context.timers.add(phase.name, phase.seconds);

  spdlog::info(
      "filter case: {} steps, pressure drop {:.4g} Pa, {} injected, {} captured, "
      "{} escaped, deposit thickness {:.3g} mm, max solid fraction {:.3f}",
      result.steps, result.last.pressure_drop, result.last.injected, result.last.captured,
      result.last.escaped, 1e3 * result.last.deposit.thickness, result.max_alpha);
  if (warnings > 0) spdlog::warn("{} counted warnings in all (see above for the first)", warnings);
  if (result.crossed_filter > 0)
    throw RunError(fmt::format("{} particles crossed the ideal filter", result.crossed_filter));

  if (run.output.figures) {
    render::RunFigureOptions figures;
    figures.figure.format = render::image_format_from_name(run.output.figure_format);
    figures.figure.width_px = run.output.figure_width_px;
    figures.figure.dpi = run.output.figure_dpi;
    figures.case_name = run.case_info.name;
    figures.flow_rate_unit = "m²/s";  // 2D: per unit depth
    const auto files = render::redraw_figures(context.results, figures);
    spdlog::info("figures: {} files in {}", files.size(), (context.results / "figures").string());
  }
}

}  // namespace frazil::app
