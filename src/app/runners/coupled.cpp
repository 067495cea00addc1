// solver = "coupled" on any mesh (setup/coupled_setup.hpp): the fluid and the ice particles on
// the case's 2D or 3D mesh, particles held by its walls and filter zones, released by its
// injectors. Writes the results folder:
//   series.csv     one row per step (kCoupledSeriesColumns): time, the fluid's iterations and
//                  residuals, the particle counts (injected = in_domain + escaped, checked every
//                  step), the contact solver and the solid fraction
//   monitors/      one CSV per [monitor.<name>]: the fluid's monitors (pressure differences and
//                  flow rates of named patches, valves, ...), the deposits of the filter zones
//                  and the particles crossing filter or valve zones (passage)
//   fields.pvd particles.pvd contacts.pvd   VTK every output.every_steps steps, at the figure
//                  times and at the end
//   deposit_<name>.pvd   with the VTK, where the deposit monitor <name> measured at that step:
//                  the thickness map over its zone's faces (deposit_map_output.hpp)
//   figures/       2D: solid fraction, velocity and particles at the figure times; every
//                  monitor's time series; the deposit thickness maps at the end
//   checkpoints/   every output.checkpoint_every_steps steps or _every_seconds of wall clock,
//                  at the end, when interrupted (SIGINT, SIGTERM) and, after a failed step,
//                  the last good state (coupled_any_mesh_checkpoint.hpp); `frazil run
//                  --restart` continues from one
// The built-in filter channel without [boundary] tables runs as runners/filter.cpp has it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/interrupt.hpp"
#include "app/monitors/deposit_monitor.hpp"
#include "app/monitors/passage_monitor.hpp"
#include "app/runner_registry.hpp"
#include "app/runners/checkpoint_schedule.hpp"
#include "app/runners/coupled_any_mesh_checkpoint.hpp"
#include "app/runners/deposit_map_output.hpp"
#include "app/runners/fluid_checkpoint.hpp"
#include "app/runners/last_good_state.hpp"
#include "app/runners/monitor_recorder.hpp"
#include "app/runners/snapshot_output.hpp"
#include "app/setup/coupled_setup.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/series_writer.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/filter_case.hpp"
#include "coupling/particle_boundaries.hpp"
#include "coupling/stall_monitor.hpp"
#include "coupling/zone_deposit.hpp"
#include "coupling/zone_passage.hpp"
#include "fluid/zone_upstream_side.hpp"
#include "io/checkpoint_folder.hpp"
#include "particles/particle_system.hpp"
#include "render/deposit_map_figures.hpp"
#include "render/run_figures.hpp"

namespace frazil::app {

std::unique_ptr<PreparedRun> prepare_filter(const config::ResolvedConfig& config,
                                            const RunSettings& settings);

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kCoupledSeriesColumns{
    "time",         "outer_iterations",   "residual_u",
    "residual_v",   "residual_w",         "residual_continuity",
    "injected",     "in_domain",          "escaped",
    "max_overlap",  "contact_iterations", "max_alpha",
    "capped_cells", "substeps",           "momentum_balance_error"};

void write_series_row(SeriesWriter& series, const coupling::CoupledStepReport& r, Index injected,
                      Index in_domain, Index escaped) {
  const std::vector<double> row{r.time,
                                static_cast<double>(r.outer_iterations),
                                r.residual_u,
                                r.residual_v,
                                r.residual_w,
                                r.residual_continuity,
                                static_cast<double>(injected),
                                static_cast<double>(in_domain),
                                static_cast<double>(escaped),
                                r.max_overlap,
                                static_cast<double>(r.contact_iterations),
                                r.max_alpha,
                                static_cast<double>(r.capped_cells),
                                static_cast<double>(r.substeps),
                                r.balance_error};
  for (std::size_t k = 0; k < row.size(); ++k) series.set(k, row[k]);
  series.end_row();
}

// The objects of a run, built from the set-up in the order they refer to each other.
struct CoupledRun {
  std::unique_ptr<fluid::FluidSolver> fluid;
  std::unique_ptr<particles::ParticleSystem> particles;
  coupling::ParticleBoundaries boundaries;
  std::unique_ptr<coupling::CoupledSystem> coupled;
  std::vector<PassageMonitor*> passages;  // among the fluid set-up's monitors
};

// The faces of a passage monitor's zone with their upstream sides: a valve's own; a filter's
// from the first injector's patch across the filter and valve zones, which together separate
// the domain (a filter in parallel with a by-pass does not on its own).
coupling::ZonePassage make_passage(const CoupledSetup& s, const std::string& zone,
                                   const std::vector<Real>& classes) {
  const mesh::Mesh& mesh = *s.fluid.mesh;
  const Real ice = s.injectors.front().ice_density;
  for (const auto& valve : s.fluid.valves)
    if (valve->name() == zone)
      return coupling::ZonePassage(mesh, valve->zone().faces, valve->zone().upstream_sign, ice,
                                   classes);
  std::vector<Index> separating, faces;
  for (const mesh::FaceZone& z : mesh.face_zones()) {
    const bool filter = std::any_of(s.filters.begin(), s.filters.end(),
                                    [&](const FilterZoneSetup& f) { return f.name == z.name; });
    const bool valve = std::any_of(s.fluid.valves.begin(), s.fluid.valves.end(),
                                   [&](const auto& v) { return v->name() == z.name; });
    if (filter || valve) separating.insert(separating.end(), z.faces.begin(), z.faces.end());
    if (z.name == zone) faces = z.faces;
  }
  std::sort(separating.begin(), separating.end());
  const mesh::Patch& inlet = *mesh.find_patch(s.injectors.front().patch);
  std::vector<int> sign = fluid::upstream_signs(mesh, separating, inlet, faces);
  return coupling::ZonePassage(mesh, std::move(faces), std::move(sign), ice, classes);
}

// A valve's zone holds the particles back while it is shut and lets them through while open.
void gate_particles(CoupledRun& r, const fluid::Valve& valve) {
  const Real cut = valve.is_open() ? std::numeric_limits<Real>::infinity() : 0.0;
  coupling::set_sieve_cut_diameter(r.boundaries, r.particles->planes(), valve.name(), cut);
}

CoupledRun build_run(CoupledSetup& s, Real dt) {
  CoupledRun r;
  const mesh::Mesh& mesh = *s.fluid.mesh;
  r.fluid = make_fluid_solver(s.fluid);
  r.particles = std::make_unique<particles::ParticleSystem>(s.particles);
  r.boundaries = coupling::build_particle_boundaries(mesh, s.particle_rules);
  r.particles->planes() = r.boundaries.planes;
  r.particles->set_boundary_faces(r.boundaries.faces.get());
  r.coupled = std::make_unique<coupling::CoupledSystem>(mesh, *r.fluid, *r.particles, s.coupling,
                                                        s.injectors);
  for (const DepositMonitorSetup& d : s.deposits) {
    const auto part =
        std::find_if(r.boundaries.parts.begin(), r.boundaries.parts.end(),
                     [&](const coupling::ParticleBoundaryPart& p) { return p.name == d.zone; });
    const mesh::FaceZone* zone = nullptr;
    for (const mesh::FaceZone& z : mesh.face_zones())
      if (z.name == d.zone) zone = &z;
    // The ice of the first injector (the injectors of one case release the same ice).
    coupling::ZoneDepositParams params;
    params.ice_density = s.injectors.front().ice_density;
    params.radius_bin_edges = d.size_classes;
    coupling::ZoneDeposit deposit(mesh, *zone, coupling::ZoneContacts{part->planes, part->faces},
                                  s.upstream_point, params);
    auto monitor =
        std::make_unique<DepositMonitor>(d.name, d.every_steps, std::move(deposit), *r.particles,
                                         *r.coupled, dt, mesh.dim(), d.size_classes);
    s.fluid.monitors.push_back(std::move(monitor));
  }
  for (const PassageMonitorSetup& p : s.passages) {
    auto monitor = std::make_unique<PassageMonitor>(p.name, p.every_steps, p.zone,
                                                    make_passage(s, p.zone, p.size_classes),
                                                    *r.particles, mesh.dim());
    r.passages.push_back(monitor.get());
    s.fluid.monitors.push_back(std::move(monitor));
  }
  return r;
}

render::RunFigureOptions figure_options(const RunSettings& run, int dim) {
  render::RunFigureOptions figures;
  figures.figure.format = render::image_format_from_name(run.output.figure_format);
  figures.figure.width_px = run.output.figure_width_px;
  figures.figure.dpi = run.output.figure_dpi;
  figures.case_name = run.case_info.name;
  figures.flow_rate_unit = dim == 2 ? "m²/s" : "m³/s";
  return figures;
}

// Where the run goes on from: the checkpoint's progress, or the start.
struct Resume {
  long step = 0;
  std::optional<CoupledAnyMeshProgress> progress;
};

void run_coupled(RunContext& context, CoupledSetup& s, const std::string& identity,
                 const io::CheckpointFile* restart) {
  const RunSettings& run = context.settings;
  const TimeSettings& time = *s.fluid.time;
  const Real dt = time.dt;
  const long steps = step_count(time);
  const mesh::Mesh& mesh = *s.fluid.mesh;
  CoupledRun r = build_run(s, dt);
  for (const std::string& w : s.warnings) spdlog::warn("{}", w);
  spdlog::info("particles: {} planes and {} mesh faces hold them", r.boundaries.planes.size(),
               r.boundaries.faces ? r.boundaries.faces->n_faces() : Index{0});
  coupling::StallMonitor stall(s.stall);
  std::vector<fluid::PumpCurveInlet*> pumps;
  for (const auto& pump : s.fluid.pumps) pumps.push_back(pump.get());
  std::vector<fluid::Valve*> valves;
  for (const auto& valve : s.fluid.valves) valves.push_back(valve.get());
  std::vector<coupling::ZonePassage*> passages;
  for (PassageMonitor* p : r.passages) passages.push_back(&p->passage());
  const CoupledAnyMeshObjects objects{r.fluid.get(),   pumps,  valves,  r.particles.get(),
                                      r.coupled.get(), &stall, passages};

  Resume resume;
  if (restart != nullptr) {
    resume.progress = restore_coupled_any_mesh_checkpoint(*restart, identity, objects);
    resume.step = static_cast<long>(resume.progress->step);
    for (const fluid::Valve* valve : valves) gate_particles(r, *valve);
    drop_figures_after(context.results, run, r.fluid->time(), dt);
    spdlog::info("restart from {}: step {}, t = {} s", restart->source(), resume.step,
                 r.fluid->time());
  }
  const fs::path series_file = context.results / "series.csv";
  SeriesWriter series = resume.progress
                            ? SeriesWriter(series_file, kCoupledSeriesColumns,
                                           static_cast<std::size_t>(resume.progress->series_rows))
                            : SeriesWriter(series_file, kCoupledSeriesColumns);
  MonitorRecorder monitors(s.fluid.monitors, context.results,
                           resume.progress ? &resume.progress->monitor_recordings : nullptr);
  SnapshotOutput output = resume.progress
                              ? SnapshotOutput(context.results, resume.progress->snapshots)
                              : SnapshotOutput(context.results);
  // The thickness maps of the deposit monitors, written with the VTK.
  std::vector<std::pair<const DepositMonitor*, DepositMapOutput>> deposit_maps;
  if (run.output.vtk) {
    for (const auto& m : s.fluid.monitors) {
      const auto* deposit = dynamic_cast<const DepositMonitor*>(m.get());
      if (deposit == nullptr) continue;
      deposit_maps.emplace_back(
          deposit, DepositMapOutput(context.results, deposit->name(), mesh, deposit->deposit()));
      if (resume.progress) deposit_maps.back().second.resume(r.fluid->time(), dt);
    }
  }
  const auto measured_at = [&](const DepositMonitor& d, long n) {
    return n == steps || n % d.every_steps() == 0;
  };
  const InterruptHandler interrupts;
  CheckpointSchedule schedule(run.checkpoint);
  ProgressBar progress;
  // The particles the deposit monitors hold (state 1 in particles/*.vtp), from those that
  // measured at step n (after monitors.record); empty when none did.
  std::vector<char> held;
  const auto held_at = [&](long n) {
    held.clear();
    const std::size_t count = static_cast<std::size_t>(r.particles->store().size());
    for (const auto& m : s.fluid.monitors) {
      const auto* deposit = dynamic_cast<const DepositMonitor*>(m.get());
      if (deposit == nullptr || !measured_at(*deposit, n)) continue;
      const std::vector<char>& in = deposit->last().in_deposit;
      if (in.size() != count) continue;
      held.resize(count, 0);
      for (std::size_t p = 0; p < count; ++p) held[p] = static_cast<char>(held[p] | in[p]);
    }
  };
  auto snapshot = [&](Real t, bool figure, long n = -1) {
    auto timer = context.timers.scope("output");
    coupling::FilterSnapshot snap =
        coupling::coupled_snapshot(t, mesh, *r.fluid, *r.particles, *r.coupled);
    if (n >= 0) {
      held_at(n);
      snap.particle_in_deposit = held;
    }
    if (run.output.vtk) output.write_vtk(snap);
    for (auto& [deposit, map] : deposit_maps)
      if (n >= 0 && measured_at(*deposit, n) && !deposit->last().face_thickness.empty())
        map.write(t, deposit->last().face_thickness);
    if (figure && run.output.figures && mesh.dim() == 2) output.write_figure_data(snap);
  };
  auto checkpoint_now = [&](long n) {
    return make_coupled_any_mesh_checkpoint(
        identity, objects,
        CoupledAnyMeshProgress{n, static_cast<std::int64_t>(series.rows_written()),
                               monitors.recordings(), output.collections()});
  };

  int signal = 0;
  long done = resume.step;
  Real t = r.fluid->time();
  fs::path checkpoint;
  // The state after the last step that went well: when a step fails (divergence, a stalled or
  // failed solver, a particle non-finite or lost), it is written as a checkpoint and as the last
  // VTK entry.
  LastGoodState last_good;
  for (long n = resume.step + 1; n <= steps; ++n) {
    {
      auto timer = context.timers.scope("checkpoint");
      last_good.keep(checkpoint_now(n - 1));
    }
    coupling::CoupledStepReport step;
    try {
      // The coupled step's own stages (fluid solve, particles + contacts, ...) are added to the
      // run's table at its end.
      context.timers.time("monitors", [&] {
        for (PassageMonitor* p : r.passages) p->remember();
      });
      step = r.coupled->step(dt);
      context.timers.time("monitors", [&] {
        for (PassageMonitor* p : r.passages) p->count();
      });
    } catch (const RunError& e) {
      progress.finish();
      throw last_good.stop(
          context.results, e,
          [&](const io::CheckpointFile& good) {
            restore_coupled_any_mesh_checkpoint(good, identity, objects);
            for (const fluid::Valve* valve : valves) gate_particles(r, *valve);
            snapshot(r.fluid->time(), false);
            return r.fluid->time();
          },
          run.output.vtk ? "the last entries of fields.pvd and particles.pvd" : "");
    }
    for (fluid::PumpCurveInlet* pump : pumps) pump->update(*r.fluid, dt);
    t = step.time;
    for (fluid::Valve* valve : objects.valves) {
      if (!valve->update(*r.fluid)) continue;
      gate_particles(r, *valve);
      spdlog::info("valve {}: {} at t = {:.6g} s (step {}), dp = {:.6g} Pa across {}",
                   valve->name(), valve->is_open() ? "opened" : "re-seated", t, n,
                   valve->pressure_difference(), valve->sensing_zone());
    }
    done = n;
    const Index injected = r.coupled->injected(), escaped = r.coupled->escaped();
    const Index in_domain = r.particles->store().size();
    write_series_row(series, step, injected, in_domain, escaped);
    if (injected != in_domain + escaped)
      throw RunError(
          fmt::format("step {} (t = {} s): particle count does not balance: {} "
                      "injected, {} in the domain, {} escaped",
                      n, t, injected, in_domain, escaped));
    {
      auto timer = context.timers.scope("monitors");
      monitors.record(*r.fluid, n, t, n == steps);
    }
    try {
      stall.check(step);
    } catch (const RunError&) {
      snapshot(t, false);  // the stalled state, for diagnosis; series.csv has this step
      throw;
    }
    const bool figure = is_figure_time(run, t, dt);
    signal = InterruptHandler::requested();
    if (n % run.output.every_steps == 0 || figure || n == steps || signal != 0)
      snapshot(t, figure || n == steps, n);
    if (signal != 0 || n == steps || schedule.due(n)) {
      auto timer = context.timers.scope("checkpoint");
      checkpoint = io::write_checkpoint(context.results, n, checkpoint_now(n));
      schedule.written();
    }
    if (signal != 0) break;
    progress.update(n, static_cast<double>(n) / static_cast<double>(steps));
  }
  progress.finish();
  for (const PhaseTime& stage : r.coupled->timers().phases()) context.timers.add(stage);
  monitors.report(*r.fluid);
  spdlog::info("coupled run: {} steps, {} injected, {} in the domain, {} escaped", done,
               r.coupled->injected(), r.particles->store().size(), r.coupled->escaped());
  if (!checkpoint.empty()) spdlog::info("checkpoint: {}", checkpoint.string());

  if (run.output.figures) {
    auto timer = context.timers.scope("figures");
    const render::RunFigureOptions options = figure_options(run, mesh.dim());
    std::size_t n = 0;
    if (mesh.dim() == 2) n += render::redraw_figures(context.results, options).size();
    // The deposit thickness maps at the last snapshot, as `frazil plot` draws them.
    n += render::draw_deposit_maps(context.results, context.results / "figures", options.figure,
                                   options.case_name)
             .size();
    n += monitors.draw(context.results / "figures", options.figure, false);
    spdlog::info("figures: {} files in {}", n, (context.results / "figures").string());
  }
  if (signal != 0)
    throw RunInterrupted(signal,
                         fmt::format("interrupted by {} after step {} of {} (t = {:.6g} "
                                     "s); checkpoint {}",
                                     signal_name(signal), done, steps, t, checkpoint.string()));
}

class PreparedCoupledRun : public PreparedRun {
 public:
  PreparedCoupledRun(CoupledSetup setup, std::optional<io::CheckpointFile> restart)
      : setup_(std::move(setup)),
        identity_(coupled_any_mesh_identity(setup_)),
        restart_(std::move(restart)) {}
  std::string summary() const override { return setup_.summary(); }
  void run(RunContext& context) override {
    run_coupled(context, setup_, identity_, restart_ ? &*restart_ : nullptr);
  }

 private:
  CoupledSetup setup_;
  std::string identity_;
  std::optional<io::CheckpointFile> restart_;
};

}  // namespace

std::unique_ptr<PreparedRun> prepare_coupled(const config::ResolvedConfig& config,
                                             const RunSettings& settings) {
  if (!is_coupled_case_on_any_mesh(config)) return prepare_filter(config, settings);
  CoupledSetup setup = build_coupled_setup(config, settings);
  // The checkpoint is read and matched with the case before anything is written.
  std::optional<io::CheckpointFile> restart;
  if (settings.checkpoint.restart_from) {
    restart = io::CheckpointFile::read(*settings.checkpoint.restart_from);
    check_case_identity(*restart, coupled_any_mesh_identity(setup));
    const std::vector<std::int64_t> progress = restart->integers("run.progress");
    const long steps = step_count(*setup.fluid.time);
    const std::int64_t step = progress.empty() ? 0 : progress.front();
    if (step >= steps)
      throw InputError(fmt::format("checkpoint is at step {} and the run ends at step {}: "
                                   "nothing to continue (raise time.steps or time.end_time)",
                                   step, steps),
                       {restart->source(), 0, 0});
  }
  return std::make_unique<PreparedCoupledRun>(std::move(setup), std::move(restart));
}

}  // namespace frazil::app
