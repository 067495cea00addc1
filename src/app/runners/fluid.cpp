// solver = "fluid": the flow alone on the case's mesh (setup/fluid_setup.hpp). Solves the
// steady equations (fluid.steady) or steps in time, and writes the results folder:
//   series.csv         steady: one row per SIMPLE iteration (iteration, residual_u, residual_v,
//                      residual_w, residual_continuity, mass_imbalance); transient: one row per
//                      step (time, outer_iterations, the same residuals)
//   monitors/          one CSV per [monitor.<name>] (monitors/monitor.hpp)
//   fields.pvd fields/*.vtu   cell data velocity, pressure; transient: every output.every_steps
//                      steps and at the end; steady: the converged state
//   figures/           velocity magnitude and pressure maps of the final state (2D meshes),
//                      their figure data in figures/data/ (for `frazil plot`), and each
//                      monitor's time series
//   checkpoints/       transient: checkpoint_<step>.fzc every output.checkpoint_every_steps
//                      steps or output.checkpoint_every_seconds of wall clock, at the end and
//                      when interrupted (SIGINT, SIGTERM; interrupt.hpp); the newest two kept
// and logs each monitor's closing report (its last values, comparisons with references).
// `frazil run --restart` continues a transient run from a checkpoint (fluid_checkpoint.hpp):
// the solver's state is restored and series.csv, monitors/ and fields.pvd carry on from the rows
// and entries they had at the checkpoint.
#include <algorithm>
#include <array>
#include <chrono>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/interrupt.hpp"
#include "app/runner_registry.hpp"
#include "app/runners/checkpoint_schedule.hpp"
#include "app/runners/fluid_checkpoint.hpp"
#include "app/runners/last_good_state.hpp"
#include "app/runners/monitor_recorder.hpp"
#include "app/setup/fluid_setup.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/series_writer.hpp"
#include "io/checkpoint_folder.hpp"
#include "io/pvd_collection.hpp"
#include "io/vtk_unstructured.hpp"
#include "render/figure_data.hpp"
#include "render/run_figures.hpp"

namespace frazil::app {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kSteadyColumns{
    "iteration", "residual_u", "residual_v", "residual_w", "residual_continuity", "mass_imbalance"};
const std::vector<std::string> kTransientColumns{
    "time",       "outer_iterations",    "residual_u",    "residual_v",
    "residual_w", "residual_continuity", "mass_imbalance"};

void write_residuals(SeriesWriter& series, std::size_t first, const fluid::IterationReport& it) {
  for (std::size_t d = 0; d < 3; ++d) series.set(first + d, it.momentum_residual[d]);
  series.set(first + 3, it.continuity);
  series.set(first + 4, it.mass_imbalance);
}

class FieldOutput {
 public:
  // `resumed`: the entries of fields.pvd at the checkpoint a run continues from.
  FieldOutput(const fs::path& results, const mesh::Mesh& mesh,
              const std::vector<io::PvdCollection::Entry>* resumed)
      : results_(results), mesh_(mesh), fields_(results / "fields.pvd") {
    fs::create_directories(results / "fields");
    if (resumed == nullptr) return;
    std::error_code ignored;
    fs::remove(results / "fields.pvd", ignored);  // entries after the checkpoint go
    for (const io::PvdCollection::Entry& e : *resumed) fields_.add(e.time, e.file, e.part);
    count_ = static_cast<int>(resumed->size());
  }
  const std::vector<io::PvdCollection::Entry>& entries() const { return fields_.entries(); }
  void write(const fluid::FluidSolver& f, Real time) {
    // io fields are spans: every array lives until the file is written.
    std::vector<Vec3> u(static_cast<std::size_t>(mesh_.n_cells()));
    for (Index c = 0; c < mesh_.n_cells(); ++c) u[c] = f.velocity().at(c);
    io::FieldSet cells;
    cells.vectors.push_back({"velocity", u});
    cells.scalars.push_back({"pressure", f.pressure()});
    const fs::path file = fs::path("fields") / fmt::format("fields_{:05d}.vtu", count_++);
    io::write_vtu(results_ / file, mesh_, cells);
    fields_.add(time, file);
  }

 private:
  fs::path results_;
  const mesh::Mesh& mesh_;
  io::PvdCollection fields_;
  int count_ = 0;
};

render::FigureOptions figure_options(const RunSettings& run) {
  render::FigureOptions options;
  options.format = render::image_format_from_name(run.output.figure_format);
  options.width_px = run.output.figure_width_px;
  options.dpi = run.output.figure_dpi;
  return options;
}

// Velocity magnitude and pressure maps of a 2D state (figure data first, then the figures).
void draw_field_maps(const RunContext& context, const mesh::Mesh& m, const fluid::FluidSolver& f,
                     Real time) {
  if (m.dim() != 2) {
    spdlog::info("figures: no field maps for a 3D mesh (open fields.pvd in ParaView)");
    return;
  }
  render::Snapshot snap;
  snap.time = time;
  std::vector<std::array<double, 2>> corners;
  render::CellField speed{"velocity_magnitude", "m/s", {}}, pressure{"pressure", "Pa", {}};
  for (Index c = 0; c < m.n_cells(); ++c) {
    corners.clear();
    for (Index p : m.cell_points(c)) corners.push_back({m.points()[p].x(), m.points()[p].y()});
    snap.mesh.add_polygon(corners);
    speed.values.push_back(f.velocity().at(c).norm());
    pressure.values.push_back(f.pressure()[c]);
  }
  snap.fields = {speed, pressure};
  const fs::path figures = context.results / "figures";
  fs::create_directories(figures / "data");
  render::write_snapshot(figures / "data" / render::snapshot_file_name(time), snap);
  render::RunFigureOptions options;
  options.figure = figure_options(context.settings);
  options.case_name = context.settings.case_info.name;
  options.fields = {"velocity_magnitude", "pressure"};
  options.series = false;
  options.contacts = false;
  options.panel = false;
  render::draw_run_figures(figures, {snap}, nullptr, options);
}

void solve_steady(RunContext& context, FluidSetup& s, fluid::FluidSolver& f,
                  MonitorRecorder& monitors, FieldOutput& output) {
  SeriesWriter series(context.results / "series.csv", kSteadyColumns);
  ProgressBar progress;
  const int cap = s.params.max_steady_iterations;
  fluid::StepReport r;
  {
    auto t = context.timers.scope("steady solve");
    r = f.solve_steady([&](int it, const fluid::IterationReport& report, bool converged) {
      series.set(std::size_t{0}, static_cast<double>(it));
      write_residuals(series, 1, report);
      series.end_row();
      monitors.record(f, it, static_cast<Real>(it), converged || it == cap);
      progress.update(it, static_cast<double>(it) / cap);
    });
  }
  progress.finish();
  spdlog::info("steady solve: {} iterations, {}converged (final residual {:.3g})",
               r.outer_iterations, r.converged ? "" : "NOT ",
               r.iterations.empty() ? 0.0 : r.last().max_residual(s.mesh->dim()));
  if (context.settings.output.vtk) output.write(f, 0.0);
  if (!r.converged)
    throw RunError(fmt::format(
        "steady solve not converged to fluid.outer_tolerance = {} in {} iterations (raise "
        "fluid.max_steady_iterations or lower the relaxation factors); the last state is in "
        "fields.pvd",
        s.params.outer_tolerance, r.outer_iterations));
}

struct TransientEnd {
  Real time = 0.0;
  long step = 0;
  int signal = 0;  // the interrupting signal, or 0
  fs::path checkpoint;
};

TransientEnd step_in_time(RunContext& context, FluidSetup& s, fluid::FluidSolver& f,
                          MonitorRecorder& monitors, FieldOutput& output,
                          const FluidRunProgress* resumed) {
  const fs::path series_file = context.results / "series.csv";
  std::optional<SeriesWriter> series;
  if (resumed != nullptr) {
    series.emplace(series_file, kTransientColumns, static_cast<std::size_t>(resumed->series_rows));
  } else {
    series.emplace(series_file, kTransientColumns);
  }
  const long steps = step_count(*s.time);
  const RunSettings& run = context.settings;
  CheckpointSchedule schedule(run.checkpoint);
  const InterruptHandler interrupts;
  ProgressBar progress;
  TransientEnd end;
  end.time = f.time();
  const long first = resumed != nullptr ? static_cast<long>(resumed->step) + 1 : 1;
  // The state after the last step that went well: when a step fails (divergence), it is
  // written as a checkpoint and as the last entry of fields.pvd.
  LastGoodState last_good;
  const std::string identity = fluid_case_identity(s);
  for (long n = first; n <= steps; ++n) {
    {
      auto t = context.timers.scope("checkpoint");
      last_good.keep(make_fluid_checkpoint(
          identity, s, f,
          FluidRunProgress{n - 1, static_cast<std::int64_t>(series->rows_written()),
                           monitors.recordings(), output.entries()}));
    }
    fluid::StepReport r;
    try {
      auto t = context.timers.scope("fluid step");
      r = f.step(s.time->dt);
    } catch (const RunError& e) {
      progress.finish();
      const bool vtk = context.settings.output.vtk;
      throw last_good.stop(
          context.results, e,
          [&](const io::CheckpointFile& good) {
            restore_fluid_checkpoint(good, s, f);
            if (vtk) output.write(f, f.time());
            return f.time();
          },
          vtk ? "the last entry of fields.pvd" : "");
    }
    end.time = r.time;
    end.step = n;
    for (const auto& pump : s.pumps) pump->update(f, s.time->dt);
    for (const auto& valve : s.valves) {
      if (!valve->update(f)) continue;
      spdlog::info("valve {}: {} at t = {:.6g} s (step {}), dp = {:.6g} Pa across {}",
                   valve->name(), valve->is_open() ? "opened" : "re-seated", end.time, n,
                   valve->pressure_difference(), valve->sensing_zone());
    }
    series->set(std::size_t{0}, end.time);
    series->set(std::size_t{1}, r.outer_iterations);
    write_residuals(*series, 2, r.last());
    series->end_row();
    {
      auto t = context.timers.scope("monitors");
      monitors.record(f, n, end.time, n == steps);
    }
    bool fields_written = false;
    if (run.output.vtk && (n % run.output.every_steps == 0 || n == steps)) {
      auto t = context.timers.scope("output");
      output.write(f, end.time);
      fields_written = true;
    }
    end.signal = InterruptHandler::requested();
    if (end.signal != 0 || n == steps || schedule.due(n)) {
      auto t = context.timers.scope("checkpoint");
      const FluidRunProgress at{n, static_cast<std::int64_t>(series->rows_written()),
                                monitors.recordings(), output.entries()};
      end.checkpoint =
          io::write_checkpoint(context.results, n, make_fluid_checkpoint(identity, s, f, at));
      schedule.written();
    }
    if (end.signal != 0) {
      // The state where the run stopped, for a look; a restart drops this entry (the
      // checkpoint lists the fields.pvd entries before it).
      if (run.output.vtk && !fields_written) output.write(f, end.time);
      break;
    }
    progress.update(n, static_cast<double>(n) / static_cast<double>(steps));
  }
  progress.finish();
  for (const auto& pump : s.pumps)
    spdlog::info("pump inlet: Q = {:.6g} m^{}/s against a system pressure drop of {:.6g} Pa",
                 pump->flow_rate(), s.mesh->dim(), pump->last_system_pressure_drop());
  for (const auto& valve : s.valves)
    spdlog::info("valve {}: {} at the end, {} openings, {} re-seatings", valve->name(),
                 valve->is_open() ? "open" : "shut",
                 std::count_if(valve->events().begin(), valve->events().end(),
                               [](const fluid::ValveEvent& e) { return e.opened; }),
                 std::count_if(valve->events().begin(), valve->events().end(),
                               [](const fluid::ValveEvent& e) { return !e.opened; }));
  if (!end.checkpoint.empty()) spdlog::info("checkpoint: {}", end.checkpoint.string());
  return end;
}

void run_fluid(RunContext& context, FluidSetup& s, const io::CheckpointFile* restart) {
  std::unique_ptr<fluid::FluidSolver> f = make_fluid_solver(s);
  std::optional<FluidRunProgress> resumed;
  if (restart != nullptr) {
    resumed = restore_fluid_checkpoint(*restart, s, *f);
    spdlog::info("restart from {}: step {}, t = {} s", restart->source(), resumed->step, f->time());
  }
  MonitorRecorder monitors(s.monitors, context.results,
                           resumed ? &resumed->monitor_recordings : nullptr);
  FieldOutput output(context.results, *s.mesh, resumed ? &resumed->fields : nullptr);
  TransientEnd end;
  if (s.steady) {
    solve_steady(context, s, *f, monitors, output);
  } else {
    end = step_in_time(context, s, *f, monitors, output, resumed ? &*resumed : nullptr);
  }
  monitors.report(*f);
  if (context.settings.output.figures) {
    auto t = context.timers.scope("figures");
    draw_field_maps(context, *s.mesh, *f, end.time);
    const std::size_t n =
        monitors.draw(context.results / "figures", figure_options(context.settings), s.steady);
    spdlog::info("figures in {} ({} of monitors)", (context.results / "figures").string(), n);
  }
  if (end.signal != 0) {
    throw RunInterrupted(
        end.signal, fmt::format("interrupted by {} after step {} of {} (t = {:.6g} s); "
                                "checkpoint {}",
                                signal_name(end.signal), end.step, step_count(*s.time), end.time,
                                end.checkpoint.string()));
  }
}

class PreparedFluidRun : public PreparedRun {
 public:
  PreparedFluidRun(FluidSetup setup, std::optional<io::CheckpointFile> restart)
      : setup_(std::move(setup)), restart_(std::move(restart)) {}
  std::string summary() const override { return setup_.summary(); }
  void run(RunContext& context) override {
    run_fluid(context, setup_, restart_ ? &*restart_ : nullptr);
  }

 private:
  FluidSetup setup_;
  std::optional<io::CheckpointFile> restart_;
};

}  // namespace

std::unique_ptr<PreparedRun> prepare_fluid(const config::ResolvedConfig& config,
                                           const RunSettings& settings) {
  FluidSetup setup = build_fluid_setup(config);
  if (setup.steady) {
    refuse_checkpoints(config, settings.checkpoint,
                       "not supported by a steady run (fluid.steady = true); checkpoints and "
                       "restarts are for transient runs");
  }
  // The checkpoint is read and matched with the case before anything is written.
  std::optional<io::CheckpointFile> restart;
  if (settings.checkpoint.restart_from) {
    restart = io::CheckpointFile::read(*settings.checkpoint.restart_from);
    check_fluid_checkpoint(*restart, setup);
    const std::vector<std::int64_t> progress = restart->integers("run.progress");
    const long steps = step_count(*setup.time);
    const std::int64_t step = progress.empty() ? 0 : progress.front();
    if (step >= steps) {
      throw InputError(fmt::format("checkpoint is at step {} and the run ends at step {}: "
                                   "nothing to continue (raise time.steps or time.end_time)",
                                   step, steps),
                       {restart->source(), 0, 0});
    }
  }
  return std::make_unique<PreparedFluidRun>(std::move(setup), std::move(restart));
}

}  // namespace frazil::app
