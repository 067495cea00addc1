// The run of the filter case (filter_case.hpp): the set-up, then per time step the coupled step
// (coupled_step.hpp), the pump's operating point, the monitors and the row of series.csv
// (filter_monitors.hpp), the stall check (stall_monitor.hpp), the snapshots and the caller's
// after-step callback (checkpoints), between the caller's before-step callback and, when the
// step fails, its failed-step one; a restart restores the objects before the first step.

#include "coupling/filter_case.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "core/phase_timers.hpp"
#include "core/series_writer.hpp"
#include "fluid/fluid_solver.hpp"
#include "mesh/mesh.hpp"
#include "particles/particle_system.hpp"

namespace frazil::coupling {

namespace {

std::vector<particles::Plane> channel_planes(const FilterCaseParams& p, Index& filter_plane) {
  std::vector<particles::Plane> planes;
  auto add = [&](Vec3 point, Vec3 normal, particles::PlaneInteraction kind, std::string name) {
    particles::Plane pl;
    pl.point = point;
    pl.normal = normal;
    pl.interaction = kind;
    pl.name = std::move(name);
    planes.push_back(pl);
  };
  using PI = particles::PlaneInteraction;
  add(Vec3(0, 0, 0), Vec3(0, 1, 0), PI::block, "bottom");
  add(Vec3(0, p.height, 0), Vec3(0, -1, 0), PI::block, "top");
  filter_plane = static_cast<Index>(planes.size());
  add(Vec3(p.filter_x, 0, 0), Vec3(-1, 0, 0), PI::block, "filter");  // ideal filter
  add(Vec3(0, 0, 0), Vec3(1, 0, 0), PI::escape, "inlet");
  add(Vec3(p.length, 0, 0), Vec3(-1, 0, 0), PI::escape, "outlet");
  return planes;
}

// The times of params.snapshot_times that a step hits (within dt/2), and the run's end.
class SnapshotSchedule {
 public:
  SnapshotSchedule(const std::vector<Real>& times, Real dt) : times_(times), dt_(dt) {}
  bool due(Real time, bool last_step) {
    while (next_ < times_.size() && times_[next_] < time - 0.5 * dt_)
      ++next_;  // times before the run's start or skipped
    if (next_ < times_.size() && std::abs(times_[next_] - time) <= 0.5 * dt_) {
      ++next_;
      return true;
    }
    return last_step;
  }

 private:
  const std::vector<Real>& times_;
  Real dt_;
  std::size_t next_ = 0;
};

FilterSnapshot snapshot_of(const FilterMonitors& m, const mesh::Mesh& mesh,
                           const fluid::FluidSolver& fluid, const particles::ParticleSystem& parts,
                           const CoupledSystem& sys) {
  FilterSnapshot s = coupled_snapshot(m.time, mesh, fluid, parts, sys);
  s.particle_in_deposit = m.deposit.in_deposit;
  return s;
}

}  // namespace

FilterSnapshot coupled_snapshot(Real time, const mesh::Mesh& mesh, const fluid::FluidSolver& fluid,
                                const particles::ParticleSystem& parts, const CoupledSystem& sys) {
  const auto& st = parts.store();
  FilterSnapshot s;
  s.time = time;
  s.mesh = &mesh;
  s.velocity = &fluid.velocity();
  s.pressure = fluid.pressure();
  s.solid_fraction = sys.solid_fraction().alpha();
  s.viscosity = sys.viscosity();
  s.particle_position = st.position();
  s.particle_velocity = st.velocity();
  s.particle_radius = st.radius();
  s.particle_state = st.state();
  // Net contact force per particle from the last projection; in store order unless particles
  // were removed since (escape), in which case it is left out.
  if (parts.contact_force().size() == st.radius().size())
    s.particle_contact_force = parts.contact_force();
  s.contacts = &parts.contact_network();
  return s;
}

mesh::Mesh make_filter_mesh(const FilterCaseParams& params) {
  mesh::ChannelSpec spec{params.length, params.height, params.nx, params.ny};
  spec.filter_x = params.filter_x;
  return mesh::make_channel_2d(spec);
}

FilterCaseResult run_filter_case(const FilterCaseParams& params,
                                 const std::filesystem::path& out_dir, const FilterCallbacks& cb) {
  params.validate();
  const auto wall0 = std::chrono::steady_clock::now();
  FilterCaseResult result;

  // --- set-up: mesh, fluid, particles, coupling ----------------------------------------------
  const mesh::Mesh mesh = make_filter_mesh(params);
  const mesh::FaceZone* zone = mesh.find_zone("filter");
  const Real filter_x =
      zone && !zone->faces.empty() ? mesh.face_centroid(zone->faces[0])[0] : params.filter_x;
  fluid::BoundaryConditions bcs(mesh);
  std::optional<fluid::PumpCurveInlet> pump;
  if (params.pump_curve) {
    fluid::PumpCurveInletSettings ps;
    ps.relaxation = params.pump_relaxation;
    ps.initial_flow_rate = params.inlet_velocity * params.height;
    pump.emplace(mesh, *params.pump_curve, ps, params.fluid.density);
    bcs.set("inlet", pump->boundary_condition());
  } else {
    bcs.set("inlet", fluid::PatchBc::uniform_inlet(Vec3(params.inlet_velocity, 0, 0)));
  }
  bcs.set("outlet", fluid::PatchBc::pressure_outlet(0.0));
  fluid::FluidSolver fluid(mesh, params.fluid, bcs);
  fluid.set_initial_condition([&](const Vec3&) { return Vec3(params.inlet_velocity, 0, 0); },
                              [](const Vec3&) { return 0.0; });
  if (params.filter_medium) {
    if (!zone || zone->faces.empty()) throw InputError("filter case: the mesh has no filter zone");
    fluid.set_porous_jump(zone->faces, *params.filter_medium);
  }

  particles::ParticleSystem parts(params.particles);
  Index filter_plane = kInvalidIndex;
  FilterCaseParams p = params;
  p.filter_x = filter_x;
  parts.planes() = channel_planes(p, filter_plane);

  // One injector, on the channel's inlet patch (x = 0, across the height).
  CoupledSystem sys(mesh, fluid, parts, params.coupling, {params.injection});

  FilterMonitor monitor(FilterProbe{&mesh, &fluid, &parts, &sys, filter_plane, filter_x,
                                    zone ? zone->name : "filter", params.dt});
  StallMonitor stall(params.stall_limits());
  const FilterCaseObjects objects{&mesh,    &fluid, pump ? &*pump : nullptr, &parts, &sys,
                                  &monitor, &stall};
  const bool restarted = static_cast<bool>(cb.on_restart);
  const FilterResume resume = restarted ? cb.on_restart(objects) : FilterResume{};
  std::unique_ptr<SeriesWriter> series;
  if (params.write_series) {
    std::filesystem::create_directories(out_dir);
    const std::filesystem::path file = out_dir / "series.csv";
    series = restarted
                 ? std::make_unique<SeriesWriter>(file, kFilterSeriesColumns, resume.series_rows)
                 : std::make_unique<SeriesWriter>(file, kFilterSeriesColumns);
  }
  SnapshotSchedule schedule(params.snapshot_times, params.dt);
  PhaseTimers timers;
  auto snapshot = [&](const FilterMonitors& m) {
    if (cb.on_snapshot) cb.on_snapshot(snapshot_of(m, mesh, fluid, parts, sys));
  };

  // --- time loop: the stages of a step -------------------------------------------------------
  for (long n = resume.steps_done; n < params.steps; ++n) {
    FilterMonitors m;
    m.inlet_velocity = pump ? pump->speed() : params.inlet_velocity;
    if (cb.before_step) cb.before_step(objects, n, series ? series->rows_written() : 0);
    try {
      m.step = sys.step(params.dt);
    } catch (const RunError& e) {
      if (cb.on_failed_step) cb.on_failed_step(objects, e);
      throw;
    }
    if (pump) pump->update(fluid, params.dt);  // the operating point for the next step
    timers.time("monitors", [&] { monitor.measure(m, cb.on_warning); });
    if (series) timers.time("series", [&] { write_series_row(*series, m); });
    if (cb.on_step) cb.on_step(m);
    try {
      stall.check(m.step);
    } catch (const RunError&) {
      snapshot(m);  // the stalled state, for diagnosis; series.csv already has this step
      throw;
    }
    const bool snapshot_due = schedule.due(m.time, n + 1 == params.steps);
    if (snapshot_due) timers.time("snapshots", [&] { snapshot(m); });
    result.last = m;
    result.steps = n + 1;
    if (cb.after_step && cb.after_step(objects, n + 1, series ? series->rows_written() : 0)) {
      if (!snapshot_due) timers.time("snapshots", [&] { snapshot(m); });
      result.stopped = true;
      break;
    }
  }

  const FilterRunTotals& totals = monitor.totals();
  result.max_pressure_drop = totals.max_pressure_drop;
  result.capped_cell_events = totals.capped_cell_events;
  result.crossed_filter = totals.crossed_filter;
  result.max_alpha = totals.max_alpha;
  result.balance_error = sys.exchange().balance().relative_error();
  result.phases = sys.timers().phases();
  result.phases.insert(result.phases.end(), timers.phases().begin(), timers.phases().end());
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace frazil::coupling
