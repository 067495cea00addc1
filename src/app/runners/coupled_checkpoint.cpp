#include "app/runners/coupled_checkpoint.hpp"

#include <bit>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "app/runners/coupled_records.hpp"
#include "app/runners/fluid_checkpoint.hpp"
#include "core/error.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/filter_monitors.hpp"
#include "coupling/stall_monitor.hpp"
#include "fluid/fluid_solver.hpp"
#include "particles/particle_system.hpp"

namespace frazil::app {
namespace {

void add_monitor_records(io::CheckpointFile& c, const coupling::FilterMonitor& monitor,
                         const coupling::StallMonitor& stall) {
  const coupling::FilterRunTotals& t = monitor.totals();
  c.add("monitor.totals", std::vector<Real>{t.max_pressure_drop, t.max_alpha});
  c.add("monitor.counters", std::vector<std::int64_t>{t.capped_cell_events, t.crossed_filter});
  add_stall_records(c, stall);
}

void restore_monitor_records(const CheckpointRecords& r, coupling::FilterMonitor& monitor,
                             coupling::StallMonitor& stall) {
  const std::vector<Real> totals = r.reals("monitor.totals", 2);
  const std::vector<std::int64_t> counts = r.ints("monitor.counters", 2);
  coupling::FilterRunTotals t;
  t.max_pressure_drop = totals[0];
  t.max_alpha = totals[1];
  t.capped_cell_events = static_cast<Index>(counts[0]);
  t.crossed_filter = static_cast<Index>(counts[1]);
  monitor.restore_totals(t);
  restore_stall_records(r, stall);
}

std::vector<const fluid::PumpCurveInlet*> pumps_of(const coupling::FilterCaseObjects& o) {
  if (o.pump == nullptr) return {};
  return {o.pump};
}

}  // namespace

std::string coupled_case_identity(const coupling::FilterCaseParams& p, const mesh::Mesh& mesh) {
  const coupling::CouplingParams& c = p.coupling;
  const coupling::InjectionParams& i = p.injection;
  std::string text;
  text += "solver = coupled\n";
  text += mesh_identity(mesh);
  text += fmt::format("mesh.filter_x = {}\n", p.filter_x);
  text += fmt::format("fluid.order = {}\n", p.fluid.order);
  text += fmt::format("fluid.algorithm = {}\n", p.fluid.algorithm);
  text += fmt::format("fluid.time_scheme = {}\n", p.fluid.time_scheme);
  text += fmt::format("fluid.density = {}\n", p.fluid.density);
  text += fmt::format("fluid.viscosity = {}\n", p.fluid.viscosity);
  text += fmt::format("inlet = {}\n", p.pump_curve ? "pump curve" : "fixed velocity");
  if (p.filter_medium) {
    text += fmt::format("filter.medium = permeability {}, thickness {}, inertial resistance {}\n",
                        p.filter_medium->permeability, p.filter_medium->thickness,
                        p.filter_medium->inertial_resistance);
  } else {
    text += "filter.medium = none\n";
  }
  text += coupled_model_identity(c, p.particles);
  text += "injection.injectors = 1\n";  // the case's one injector
  text += injection_identity(i, "injection.");
  return text;
}

void check_coupled_checkpoint(const io::CheckpointFile& checkpoint,
                              const coupling::FilterCaseParams& params) {
  check_case_identity(checkpoint,
                      coupled_case_identity(params, coupling::make_filter_mesh(params)));
}

io::CheckpointFile make_coupled_checkpoint(const std::string& identity,
                                           const coupling::FilterCaseObjects& o,
                                           const CoupledRunProgress& progress) {
  io::CheckpointFile c;
  c.add_text("case.identity", identity);
  add_fluid_solver_records(c, *o.fluid);
  add_pump_records(c, pumps_of(o));
  add_particle_records(c, *o.particles);
  add_coupling_records(c, *o.coupled);
  add_monitor_records(c, *o.monitor, *o.stall);
  c.add("run.progress", std::vector<std::int64_t>{progress.step, progress.series_rows});
  add_entries(c, "run.fields_times", "run.fields_files", progress.snapshots.fields);
  add_entries(c, "run.particles_times", "run.particles_files", progress.snapshots.particles);
  add_entries(c, "run.contacts_times", "run.contacts_files", progress.snapshots.contacts);
  return c;
}

CoupledRunProgress restore_coupled_checkpoint(const io::CheckpointFile& c,
                                              const std::string& identity,
                                              const coupling::FilterCaseObjects& o) {
  check_case_identity(c, identity);
  const CheckpointRecords r{c};
  // The fluid and the particles first: the coupling reads its id map from the store and its
  // interpolator from the fluid's velocity.
  restore_fluid_solver_records(c, *o.fluid);
  std::vector<fluid::PumpCurveInlet*> pumps;
  if (o.pump != nullptr) pumps.push_back(o.pump);
  restore_pump_records(c, pumps);
  restore_particle_records(r, *o.particles);
  restore_coupling_records(r, static_cast<std::size_t>(o.mesh->n_cells()), *o.coupled);
  restore_monitor_records(r, *o.monitor, *o.stall);

  CoupledRunProgress progress;
  const std::vector<std::int64_t> run = r.ints("run.progress", 2);
  progress.step = run[0];
  progress.series_rows = run[1];
  progress.snapshots.fields = r.entries("run.fields_times", "run.fields_files");
  progress.snapshots.particles = r.entries("run.particles_times", "run.particles_files");
  progress.snapshots.contacts = r.entries("run.contacts_times", "run.contacts_files");
  return progress;
}

}  // namespace frazil::app
