#include "app/runners/coupled_any_mesh_checkpoint.hpp"

#include <fmt/format.h>

#include "app/runners/coupled_records.hpp"
#include "app/runners/fluid_checkpoint.hpp"

namespace frazil::app {

std::string coupled_any_mesh_identity(const CoupledSetup& s) {
  // The fluid's lines (mesh, model, zones, pumps, monitors), under this solver's name.
  std::string text = fluid_case_identity(s.fluid);
  const std::string fluid_solver = "solver = fluid\n";
  if (text.starts_with(fluid_solver)) text.erase(0, fluid_solver.size());
  text.insert(0, "solver = coupled on any mesh\n");
  for (const coupling::ParticleRule& r : s.particle_rules)
    text += fmt::format("particles.rule.{} = {} {}, cut {}\n", r.name, r.zone ? "zone" : "patch",
                        particles::plane_interaction_name(r.interaction), r.cut_diameter);
  text += coupled_model_identity(s.coupling, s.particles);
  text += fmt::format("injectors = {}\n", s.injectors.size());
  for (const coupling::InjectionParams& i : s.injectors)
    text += injection_identity(i, fmt::format("injector.{}.", i.name));
  std::vector<std::string> deposits;
  for (const DepositMonitorSetup& d : s.deposits) deposits.push_back(d.name + " on " + d.zone);
  text += fmt::format("deposit monitors = {}\n", fmt::join(deposits, ", "));
  std::vector<std::string> passages;
  for (const PassageMonitorSetup& p : s.passages)
    passages.push_back(p.name + " on " + p.zone +
                       (p.size_classes.empty() ? std::string()
                                               : fmt::format(" (size classes {:.17g} m)",
                                                             fmt::join(p.size_classes, " "))));
  text += fmt::format("passage monitors = {}\n", fmt::join(passages, ", "));
  return text;
}

io::CheckpointFile make_coupled_any_mesh_checkpoint(const std::string& identity,
                                                    const CoupledAnyMeshObjects& o,
                                                    const CoupledAnyMeshProgress& progress) {
  io::CheckpointFile c;
  c.add_text("case.identity", identity);
  add_fluid_solver_records(c, *o.fluid);
  add_pump_records(c, std::vector<const fluid::PumpCurveInlet*>(o.pumps.begin(), o.pumps.end()));
  add_valve_records(c, std::vector<const fluid::Valve*>(o.valves.begin(), o.valves.end()));
  add_particle_records(c, *o.particles);
  add_coupling_records(c, *o.coupled);
  add_stall_records(c, *o.stall);
  for (std::size_t k = 0; k < o.passages.size(); ++k) {
    const coupling::ZonePassageTotals& t = o.passages[k]->totals();
    c.add(fmt::format("passage.{}.counts", k), std::vector<std::int64_t>{t.passed, t.returned});
    c.add(fmt::format("passage.{}.mass", k), std::vector<double>{t.passed_mass, t.returned_mass});
    c.add(fmt::format("passage.{}.class_counts", k), t.passed_by_class);
    c.add(fmt::format("passage.{}.class_mass", k), t.passed_mass_by_class);
  }
  c.add("run.progress", std::vector<std::int64_t>{progress.step, progress.series_rows});
  c.add("run.monitor_recordings", progress.monitor_recordings);
  add_entries(c, "run.fields_times", "run.fields_files", progress.snapshots.fields);
  add_entries(c, "run.particles_times", "run.particles_files", progress.snapshots.particles);
  add_entries(c, "run.contacts_times", "run.contacts_files", progress.snapshots.contacts);
  return c;
}

CoupledAnyMeshProgress restore_coupled_any_mesh_checkpoint(const io::CheckpointFile& c,
                                                           const std::string& identity,
                                                           const CoupledAnyMeshObjects& o) {
  check_case_identity(c, identity);
  const CheckpointRecords r{c};
  // The fluid and the particles first: the coupling reads its id map from the store and its
  // interpolator from the fluid's velocity.
  restore_fluid_solver_records(c, *o.fluid);
  restore_pump_records(c, o.pumps);
  restore_valve_records(c, o.valves, *o.fluid);
  restore_particle_records(r, *o.particles);
  restore_coupling_records(r, static_cast<std::size_t>(o.fluid->velocity().size()), *o.coupled);
  restore_stall_records(r, *o.stall);
  for (std::size_t k = 0; k < o.passages.size(); ++k) {
    const std::vector<std::int64_t> n = r.ints(fmt::format("passage.{}.counts", k), 2);
    const std::vector<double> m = r.reals(fmt::format("passage.{}.mass", k), 2);
    const std::string classes = fmt::format("passage.{}.class_counts", k);
    if (!c.has(classes))
      throw InputError(fmt::format("checkpoint has no record {}: it was written before the "
                                   "passage monitors counted by size class; run the case from "
                                   "the start",
                                   classes),
                       {c.source(), 0, 0});
    const std::size_t n_classes =
        o.passages[k]->class_edges().empty() ? 0 : o.passages[k]->class_edges().size() - 1;
    const std::vector<std::int64_t> nc = r.ints(classes, n_classes);
    const std::vector<double> mc = r.reals(fmt::format("passage.{}.class_mass", k), n_classes);
    o.passages[k]->restore({n[0], n[1], m[0], m[1], nc, mc});
  }

  CoupledAnyMeshProgress progress;
  const std::vector<std::int64_t> run = r.ints("run.progress", 2);
  progress.step = run[0];
  progress.series_rows = run[1];
  progress.monitor_recordings = c.integers("run.monitor_recordings");
  progress.snapshots.fields = r.entries("run.fields_times", "run.fields_files");
  progress.snapshots.particles = r.entries("run.particles_times", "run.particles_files");
  progress.snapshots.contacts = r.entries("run.contacts_times", "run.contacts_files");
  return progress;
}

}  // namespace frazil::app
