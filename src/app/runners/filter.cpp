// solver = "coupled": the paper's filter-clogging case (src/coupling/filter_case.hpp), the
// job `make demo` runs. Reads [mesh], [fluid], [inlet], [filter], [particles], [injection],
// [coupling] into coupling::FilterCaseParams, runs it with a progress bar, writes VTK at every
// `output.every_steps` steps and at the figure times, the figure data at the figure times,
// and draws the figures at the end (render/run_figures.hpp). Checkpoints (checkpoints/, as a
// fluid run writes them) every output.checkpoint_every_steps steps or
// output.checkpoint_every_seconds of wall clock, at the end and when interrupted (SIGINT,
// SIGTERM; interrupt.hpp); `frazil run --restart` continues from one (coupled_checkpoint.hpp),
// series.csv and the .pvd collections carrying on from the rows and entries they had there. A
// step that fails writes the state after the last good step as a checkpoint and as the last VTK
// entries (last_good_state.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <spdlog/spdlog.h>

#include "app/interrupt.hpp"
#include "app/runner_registry.hpp"
#include "app/runners/checkpoint_schedule.hpp"
#include "app/runners/coupled_checkpoint.hpp"
#include "app/runners/last_good_state.hpp"
#include "app/runners/snapshot_output.hpp"
#include "app/setup/fluid_setup.hpp"
#include "app/setup/particle_setup.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "coupling/filter_case.hpp"
#include "fluid/pump_curve_inlet.hpp"
#include "io/checkpoint_folder.hpp"
#include "particles/contact/solver.hpp"
#include "particles/forces/body_forces.hpp"
#include "particles/forces/drag_law.hpp"
#include "render/run_figures.hpp"

namespace frazil::app {

namespace fs = std::filesystem;

namespace {

// [inlet]: kind = "pump_curve" needs exactly one curve: (pump_dp0, pump_q0) or the table.
void read_inlet(const config::ResolvedConfig& cfg, coupling::FilterCaseParams& p) {
  const bool quadratic = cfg.has("inlet.pump_dp0") || cfg.has("inlet.pump_q0");
  const bool table = cfg.has("inlet.pump_table_q") || cfg.has("inlet.pump_table_dp");
  if (cfg.get_string("inlet.kind") != "pump_curve") {
    for (const char* key :
         {"inlet.pump_dp0", "inlet.pump_q0", "inlet.pump_table_q", "inlet.pump_table_dp"})
      if (cfg.has(key)) throw cfg.error_at(key, "is used only with inlet.kind = \"pump_curve\"");
    return;
  }
  if (quadratic == table)
    throw cfg.error_at("inlet.kind",
                       "a pump curve needs either pump_dp0 and pump_q0 (quadratic) or "
                       "pump_table_q and pump_table_dp (table), not both and not neither");
  if (quadratic) {
    for (const char* key : {"inlet.pump_dp0", "inlet.pump_q0"})
      if (!cfg.has(key))
        throw cfg.error_at("inlet.kind", std::string("the quadratic pump curve needs ") + key);
    p.pump_curve =
        fluid::PumpCurve::quadratic(cfg.get_real("inlet.pump_dp0"), cfg.get_real("inlet.pump_q0"));
  } else {
    for (const char* key : {"inlet.pump_table_q", "inlet.pump_table_dp"})
      if (!cfg.has(key))
        throw cfg.error_at("inlet.kind", std::string("the pump table needs ") + key);
    const auto& q = cfg.get_real_array("inlet.pump_table_q");
    const auto& dp = cfg.get_real_array("inlet.pump_table_dp");
    if (const auto problem = fluid::check_pump_table(q, dp))
      throw cfg.error_at(problem->array == fluid::PumpTableProblem::Array::flow_rate
                             ? "inlet.pump_table_q"
                             : "inlet.pump_table_dp",
                         problem->message);
    p.pump_curve = fluid::PumpCurve::table(q, dp);
  }
  p.pump_relaxation = cfg.get_real("inlet.pump_relaxation");
  const Real q_start = p.inlet_velocity * p.height;
  if (q_start > p.pump_curve->max_flow_rate() * (1 + 1e-9))  // not for rounding of U H
    throw cfg.error_at("fluid.inlet_velocity",
                       fmt::format("the initial flow rate fluid.inlet_velocity * mesh.height = {} "
                                   "m^2/s exceeds the pump's free delivery {} m^2/s; allowed: "
                                   "fluid.inlet_velocity <= {} m/s",
                                   q_start, p.pump_curve->max_flow_rate(),
                                   p.pump_curve->max_flow_rate() / p.height));
}

// [filter]: medium_permeability and medium_thickness together switch on the medium's porous
// jump; medium_inertial_resistance only with them. Order 1 only (fluid/porous_jump.hpp).
void read_filter_medium(const config::ResolvedConfig& cfg, coupling::FilterCaseParams& p) {
  const bool k = cfg.has("filter.medium_permeability"), t = cfg.has("filter.medium_thickness");
  if (!k && !t) {
    if (cfg.entry("filter.medium_inertial_resistance").origin != config::Origin::default_value)
      throw cfg.error_at("filter.medium_inertial_resistance",
                         "is used only with filter.medium_permeability and "
                         "filter.medium_thickness");
    return;
  }
  if (k != t)
    throw cfg.error_at(k ? "filter.medium_permeability" : "filter.medium_thickness",
                       "the filter medium needs both filter.medium_permeability and "
                       "filter.medium_thickness");
  if (p.fluid.order != 1)
    throw cfg.error_at("filter.medium_permeability",
                       fmt::format("the filter medium (porous jump) supports fluid.order = 1 "
                                   "only, not {}",
                                   p.fluid.order));
  fluid::PorousJumpParams m;
  m.permeability = cfg.get_real("filter.medium_permeability");
  m.thickness = cfg.get_real("filter.medium_thickness");
  m.inertial_resistance = cfg.get_real("filter.medium_inertial_resistance");
  p.filter_medium = m;
}

coupling::FilterCaseParams read_filter_params(const config::ResolvedConfig& cfg,
                                              const RunSettings& run) {
  coupling::FilterCaseParams p;
  p.name = run.case_info.name;
  p.length = cfg.get_real("mesh.length");
  p.height = cfg.get_real("mesh.height");
  if (!cfg.has("mesh.filter_x"))
    throw InputError("the coupled solver needs mesh.filter_x, the ideal filter's position",
                     SourceLocation{cfg.source_name(), 0, 0});
  p.filter_x = cfg.get_real("mesh.filter_x");
  if (!(p.filter_x < p.length))
    throw cfg.error_at("mesh.filter_x", "the filter must lie inside the channel (< mesh.length)");
  p.nx = static_cast<Index>(cfg.get_int("mesh.nx"));
  p.ny = static_cast<Index>(cfg.get_int("mesh.ny"));

  p.stall_steps = static_cast<int>(cfg.get_int("coupling.stall_steps"));
  p.stall_residual_factor = cfg.get_real("coupling.stall_residual_factor");
  p.inlet_velocity = cfg.get_real("fluid.inlet_velocity");
  read_inlet(cfg, p);
  apply_fluid_keys(cfg, p.fluid);
  if (cfg.get_bool("fluid.steady"))
    throw cfg.error_at("fluid.steady", "the filter case is transient: must be false");

  apply_coupled_model_keys(cfg, run, p.fluid, p.particles, p.coupling);

  p.injection.concentration_ppm = cfg.get_real("injection.concentration_ppm");
  read_release_keys(cfg, "injection.", p.injection);
  p.injection.seed = static_cast<std::uint64_t>(cfg.get_int("injection.seed"));

  read_filter_medium(cfg, p);

  const TimeSettings time = read_time_settings(cfg);
  p.dt = time.dt;
  p.steps = step_count(time);
  return p;
}

// VTK every output.every_steps steps and at the figure times; figure data at the figure times.
std::vector<Real> snapshot_times(const RunSettings& run, long steps, Real dt) {
  std::vector<Real> times = run.output.figure_times;
  for (long n = run.output.every_steps; n <= steps; n += run.output.every_steps)
    times.push_back(static_cast<Real>(n) * dt);
  std::sort(times.begin(), times.end());
  const Real eps = 0.5 * dt;
  times.erase(std::unique(times.begin(), times.end(),
                          [eps](Real a, Real b) { return std::abs(a - b) <= eps; }),
              times.end());
  return times;
}

void run_filter(RunContext& context, const coupling::FilterCaseParams& params,
                const io::CheckpointFile* restart) {
  const RunSettings& run = context.settings;
  spdlog::info(
      "coupling: {} mode, fluid velocity at the particles by {} interpolation, closures on the "
      "{} solid fraction, added-mass coefficient {:g}",
      coupling::coupling_mode_name(params.coupling.mode),
      coupling::interpolation_name(params.coupling.interpolation),
      params.coupling.map_2d_to_3d ? "mapped" : "2D area", params.particles.added_mass_coefficient);

  std::optional<SnapshotOutput> output;  // a restart continues the collections of its checkpoint
  if (restart == nullptr) output.emplace(context.results);
  ProgressBar progress;
  long warnings = 0;
  coupling::FilterCallbacks callbacks;
  const Real end_time = static_cast<Real>(params.steps) * params.dt;
  // The end of the run is always a snapshot; when it coincides with one already written (the
  // last figure time or a VTK step) it is skipped, so each time has one .pvd entry.
  std::optional<Real> last_written;
  callbacks.on_snapshot = [&](const coupling::FilterSnapshot& s) {
    if (last_written && std::abs(s.time - *last_written) <= 0.5 * params.dt) return;
    last_written = s.time;
    const bool last = std::abs(s.time - end_time) <= 0.5 * params.dt;
    if (run.output.vtk) output->write_vtk(s);
    if (run.output.figures && (is_figure_time(run, s.time, params.dt) || last))
      output->write_figure_data(s);
  };
  callbacks.on_step = [&](const coupling::FilterMonitors& m) {
    const auto step = std::lround(m.time / params.dt);
    progress.update(step, static_cast<double>(step) / static_cast<double>(params.steps));
  };
  callbacks.on_warning = [&](const std::string& message) {
    if (warnings++ < 10) spdlog::warn("{}", message);
  };

  // The case identity of the checkpoints, computed once (it hashes the mesh).
  std::string identity;
  auto identity_of = [&](const coupling::FilterCaseObjects& objects) -> const std::string& {
    if (identity.empty()) identity = coupled_case_identity(params, *objects.mesh);
    return identity;
  };
  if (restart != nullptr) {
    callbacks.on_restart = [&](const coupling::FilterCaseObjects& objects) {
      const CoupledRunProgress at =
          restore_coupled_checkpoint(*restart, identity_of(objects), objects);
      output.emplace(context.results, at.snapshots);
      drop_figures_after(context.results, run, objects.fluid->time(), params.dt);
      spdlog::info("restart from {}: step {}, t = {} s", restart->source(), at.step,
                   objects.fluid->time());
      return coupling::FilterResume{static_cast<long>(at.step),
                                    static_cast<std::size_t>(at.series_rows)};
    };
  }
  // A checkpoint when due, at the end and on a signal, which then stops the run.
  CheckpointSchedule schedule(run.checkpoint);
  const InterruptHandler interrupts;
  int signal = 0;
  long stopped_after = 0;
  std::filesystem::path checkpoint;
  callbacks.after_step = [&](const coupling::FilterCaseObjects& objects, long steps_done,
                             std::size_t series_rows) {
    signal = InterruptHandler::requested();
    stopped_after = steps_done;
    if (signal != 0 || steps_done == params.steps || schedule.due(steps_done)) {
      auto t = context.timers.scope("checkpoint");
      const CoupledRunProgress at{steps_done, static_cast<std::int64_t>(series_rows),
                                  output->collections()};
      checkpoint = io::write_checkpoint(context.results, steps_done,
                                        make_coupled_checkpoint(identity_of(objects), objects, at));
      schedule.written();
    }
    return signal != 0;
  };
  // The state after the last step that went well: when a step fails (divergence, a failed
  // solver, a particle non-finite or lost), it is written as a checkpoint and as the last VTK
  // entries.
  LastGoodState last_good;
  callbacks.before_step = [&](const coupling::FilterCaseObjects& objects, long steps_done,
                              std::size_t series_rows) {
    auto t = context.timers.scope("checkpoint");
    const CoupledRunProgress at{steps_done, static_cast<std::int64_t>(series_rows),
                                output->collections()};
    last_good.keep(make_coupled_checkpoint(identity_of(objects), objects, at));
  };
  callbacks.on_failed_step = [&](const coupling::FilterCaseObjects& objects,
                                 const RunError& error) {
    progress.finish();
    throw last_good.stop(
        context.results, error,
        [&](const io::CheckpointFile& good) {
          restore_coupled_checkpoint(good, identity_of(objects), objects);
          const Real time = objects.fluid->time();
          // Written unless it is the last entry already (a VTK step).
          const bool written = last_written && std::abs(time - *last_written) <= 0.5 * params.dt;
          if (run.output.vtk && !written)
            output->write_vtk(coupling::coupled_snapshot(time, *objects.mesh, *objects.fluid,
                                                         *objects.particles, *objects.coupled));
          return time;
        },
        run.output.vtk ? "the last entries of fields.pvd and particles.pvd" : "");
  };

  const coupling::FilterCaseResult result =
      coupling::run_filter_case(params, context.results, callbacks);
  progress.finish();
  if (!checkpoint.empty()) spdlog::info("checkpoint: {}", checkpoint.string());
  for (const PhaseTime& phase : result.phases) context.timers.add(phase);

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
  if (signal != 0) {
    throw RunInterrupted(
        signal, fmt::format("interrupted by {} after step {} of {} (t = {:.6g} s); "
                            "checkpoint {}",
                            signal_name(signal), stopped_after, params.steps, result.last.time,
                            checkpoint.string()));
  }
}

class PreparedFilterRun : public PreparedRun {
 public:
  PreparedFilterRun(coupling::FilterCaseParams params, std::optional<io::CheckpointFile> restart)
      : params_(std::move(params)), restart_(std::move(restart)) {}
  std::string summary() const override {
    return fmt::format(
        "  channel  {} x {} m, {} x {} cells, ideal filter at x = {} m\n"
        "  time     dt = {} s, {} steps\n",
        params_.length, params_.height, params_.nx, params_.ny, params_.filter_x, params_.dt,
        params_.steps);
  }
  void run(RunContext& context) override {
    run_filter(context, params_, restart_ ? &*restart_ : nullptr);
  }

 private:
  coupling::FilterCaseParams params_;
  std::optional<io::CheckpointFile> restart_;
};

}  // namespace

std::unique_ptr<PreparedRun> prepare_filter(const config::ResolvedConfig& config,
                                            const RunSettings& run) {
  coupling::FilterCaseParams params = read_filter_params(config, run);
  params.snapshot_times = snapshot_times(run, params.steps, params.dt);
  params.validate();
  // The checkpoint is read and matched with the case before anything is written.
  std::optional<io::CheckpointFile> restart;
  if (run.checkpoint.restart_from) {
    restart = io::CheckpointFile::read(*run.checkpoint.restart_from);
    check_coupled_checkpoint(*restart, params);
    const std::vector<std::int64_t> progress = restart->integers("run.progress");
    const std::int64_t step = progress.empty() ? 0 : progress.front();
    if (step >= params.steps) {
      throw InputError(fmt::format("checkpoint is at step {} and the run ends at step {}: "
                                   "nothing to continue (raise time.steps or time.end_time)",
                                   step, params.steps),
                       {restart->source(), 0, 0});
    }
  }
  return std::make_unique<PreparedFilterRun>(std::move(params), std::move(restart));
}

}  // namespace frazil::app
