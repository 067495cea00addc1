#include "app/runners/fluid_checkpoint.hpp"

#include <map>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace frazil::app {
namespace {

// FNV-1a, 64 bits (Fowler, Noll, Vo): a signature of the mesh coordinates' bytes.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    hash ^= bytes[k];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string joined_names(const std::vector<std::string>& names) {
  return names.empty() ? "(none)" : fmt::format("{}", fmt::join(names, ", "));
}

// Calls `visit(name, array, fixed)` for every array of the state: `fixed` arrays have the size
// the set-up gives them, the others (order-1 tetrahedra, total-pressure inlets) may be empty.
template <class State, class Visit>
void for_each_array(State& s, Visit&& visit) {
  visit("fluid.u", s.u, true);
  visit("fluid.u_prev_iter", s.u_prev_iter, true);
  visit("fluid.u_old", s.u_old, true);
  visit("fluid.u_old2", s.u_old2, true);
  visit("fluid.p", s.p, true);
  visit("fluid.flux", s.flux, true);
  visit("fluid.flux_prev_iter", s.flux_prev_iter, true);
  visit("fluid.flux_old", s.flux_old, true);
  visit("fluid.flux_old2", s.flux_old2, true);
  visit("fluid.grad_ux", s.grad_u[0], true);
  visit("fluid.grad_uy", s.grad_u[1], true);
  visit("fluid.grad_uz", s.grad_u[2], true);
  visit("fluid.grad_p", s.grad_p, true);
  visit("fluid.face_mean_u", s.face_mean_u, false);
  visit("fluid.face_visc_u", s.face_visc_u, false);
  visit("fluid.boundary.velocity", s.boundary.velocity, true);
  visit("fluid.boundary.pressure", s.boundary.pressure, true);
  visit("fluid.boundary.total_pressure", s.boundary.total_pressure, false);
  visit("fluid.inlet_dynamic_pressure", s.inlet_dynamic_pressure, false);
  visit("fluid.viscosity", s.viscosity, true);
  visit("fluid.inv_permeability", s.inv_permeability, true);
  visit("fluid.forchheimer", s.forchheimer, true);
  visit("fluid.source_explicit", s.source_explicit, true);
  visit("fluid.source_implicit", s.source_implicit, true);
}

std::vector<Real> flat(const fluid::VectorField& u) {
  std::vector<Real> out;
  for (int i = 0; i < 3; ++i) out.insert(out.end(), u[i].begin(), u[i].end());
  return out;
}

std::vector<Real> flat(const std::vector<Vec3>& v) {
  std::vector<Real> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

const std::vector<Real>& flat(const std::vector<Real>& v) {
  return v;
}

struct Writer {
  io::CheckpointFile& file;
  template <class Array>
  void operator()(const char* name, const Array& array, bool) const {
    const std::vector<Real> values = flat(array);
    file.add(name, values);
  }
};

// Reads each array into the state, checking its size against the set-up's.
struct Reader {
  const io::CheckpointFile& file;

  std::vector<Real> values(const char* name, std::size_t expected, bool fixed,
                           std::size_t per_item) const {
    std::vector<Real> v = file.reals(name);
    const bool ok = fixed ? v.size() == expected : v.size() % per_item == 0;
    if (!ok) {
      throw InputError(fmt::format("checkpoint record '{}' has {} values, this case needs {}", name,
                                   v.size(), expected),
                       {file.source(), 0, 0});
    }
    return v;
  }
  void operator()(const char* name, std::vector<Real>& array, bool fixed) const {
    array = values(name, array.size(), fixed, 1);
  }
  void operator()(const char* name, std::vector<Vec3>& array, bool fixed) const {
    const std::vector<Real> v = values(name, 3 * array.size(), fixed, 3);
    array.resize(v.size() / 3);
    for (std::size_t k = 0; k < array.size(); ++k)
      array[k] = {v[3 * k], v[3 * k + 1], v[3 * k + 2]};
  }
  void operator()(const char* name, fluid::VectorField& u, bool fixed) const {
    const std::size_t n = u[0].size();
    const std::vector<Real> v = values(name, 3 * n, fixed, 3);
    for (int i = 0; i < 3; ++i) {
      const auto first = v.begin() + static_cast<std::ptrdiff_t>(i * (v.size() / 3));
      u[i].assign(first, first + static_cast<std::ptrdiff_t>(v.size() / 3));
    }
  }
};

// "key = value" lines as an ordered list.
std::vector<std::pair<std::string, std::string>> identity_lines(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    lines.emplace_back(line.substr(0, eq), line.substr(eq + 3));
  }
  return lines;
}

}  // namespace

void check_fluid_checkpoint(const io::CheckpointFile& checkpoint, const FluidSetup& setup) {
  check_case_identity(checkpoint, fluid_case_identity(setup));
}

void check_case_identity(const io::CheckpointFile& checkpoint, const std::string& our_identity) {
  const auto theirs = identity_lines(checkpoint.text("case.identity"));
  const auto ours = identity_lines(our_identity);
  std::map<std::string, std::string> there(theirs.begin(), theirs.end());
  std::vector<std::string> differences;
  for (const auto& [key, value] : ours) {
    const auto it = there.find(key);
    const std::string other = it == there.end() ? "(absent)" : it->second;
    if (other != value) {
      differences.push_back(fmt::format("{} is {} there, {} here", key, other, value));
    }
    if (it != there.end()) there.erase(it);
  }
  for (const auto& [key, value] : there) {
    differences.push_back(fmt::format("{} is {} there, (absent) here", key, value));
  }
  if (!differences.empty()) {
    throw InputError(
        fmt::format("checkpoint is from another case: {}", fmt::join(differences, "; ")),
        {checkpoint.source(), 0, 0});
  }
}

std::string mesh_identity(const mesh::Mesh& m) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const Vec3& x : m.points()) hash = fnv1a(x.data(), 3 * sizeof(Real), hash);
  std::vector<std::string> patches;
  for (const mesh::Patch& patch : m.patches()) patches.push_back(patch.name);
  std::string text;
  text += fmt::format("mesh.dimension = {}\n", m.dim());
  text += fmt::format("mesh.cells = {}\n", m.n_cells());
  text += fmt::format("mesh.faces = {}\n", m.n_faces());
  text += fmt::format("mesh.points = {}\n", m.n_points());
  text += fmt::format("mesh.coordinates_fnv1a = {:016x}\n", hash);
  text += fmt::format("mesh.patches = {}\n", joined_names(patches));
  return text;
}

std::string fluid_case_identity(const FluidSetup& setup) {
  const fluid::FluidParams& p = setup.params;
  std::vector<std::string> zones, monitors;
  for (const PorousZone& z : setup.porous_zones) zones.push_back(z.name);
  for (const auto& v : setup.valves) zones.push_back(v->name() + " (valve)");
  for (const auto& monitor : setup.monitors) monitors.push_back(monitor->name());
  std::string text;
  text += "solver = fluid\n";
  text += mesh_identity(*setup.mesh);
  text += fmt::format("fluid.steady = {}\n", setup.steady);
  text += fmt::format("fluid.order = {}\n", p.order);
  text += fmt::format("fluid.algorithm = {}\n", p.algorithm);
  text += fmt::format("fluid.time_scheme = {}\n", p.time_scheme);
  text += fmt::format("fluid.density = {}\n", p.density);
  text += fmt::format("fluid.viscosity = {}\n", p.viscosity);
  text += fmt::format("porous jump zones = {}\n", joined_names(zones));
  text += fmt::format("pump inlets = {}\n", setup.pumps.size());
  text += fmt::format("monitors = {}\n", joined_names(monitors));
  return text;
}

void add_fluid_solver_records(io::CheckpointFile& c, const fluid::FluidSolver& fluid) {
  const fluid::FluidState& s = fluid.state();
  for_each_array(s, Writer{c});
  c.add("fluid.clock", std::vector<Real>{s.time, s.dt_old, fluid.divergence_reference()});
  c.add("fluid.counters", std::vector<std::int64_t>{s.history, s.step_index});
  c.add("fluid.porous_jump", fluid.porous_jump_values());
  c.add("fluid.momentum_grad_p", flat(fluid.rebuilt_velocity_pressure_gradient()));
}

void add_pump_records(io::CheckpointFile& c,
                      const std::vector<const fluid::PumpCurveInlet*>& inlets) {
  std::vector<Real> pumps;
  std::vector<std::int64_t> updates;
  for (const fluid::PumpCurveInlet* pump : inlets) {
    const fluid::PumpCurveInlet::History h = pump->history();
    pumps.insert(pumps.end(), {h.q, h.previous_q, h.previous_dq, h.resistance, h.dp_system});
    updates.push_back(h.updates);
  }
  c.add("pump.history", pumps);
  c.add("pump.updates", updates);
}

void add_valve_records(io::CheckpointFile& c, const std::vector<const fluid::Valve*>& valves) {
  std::vector<std::int64_t> state;
  std::vector<Real> readings, events;
  for (const fluid::Valve* valve : valves) {
    const fluid::Valve::History h = valve->history();
    state.insert(state.end(), {h.open ? 1 : 0, static_cast<std::int64_t>(h.events.size())});
    readings.insert(readings.end(), {h.pressure_difference, h.flow_rate});
    for (const fluid::ValveEvent& e : h.events)
      events.insert(events.end(), {e.time, e.opened ? 1.0 : 0.0});
  }
  c.add("valve.state", state);
  c.add("valve.readings", readings);
  c.add("valve.events", events);
}

io::CheckpointFile make_fluid_checkpoint(const std::string& identity, const FluidSetup& setup,
                                         const fluid::FluidSolver& fluid,
                                         const FluidRunProgress& progress) {
  io::CheckpointFile c;
  c.add_text("case.identity", identity);
  add_fluid_solver_records(c, fluid);
  std::vector<const fluid::PumpCurveInlet*> pumps;
  for (const auto& pump : setup.pumps) pumps.push_back(pump.get());
  add_pump_records(c, pumps);
  std::vector<const fluid::Valve*> valves;
  for (const auto& valve : setup.valves) valves.push_back(valve.get());
  add_valve_records(c, valves);
  c.add("run.progress", std::vector<std::int64_t>{progress.step, progress.series_rows});
  c.add("run.monitor_rows", progress.monitor_recordings);
  std::vector<Real> times;
  std::string files;
  for (const io::PvdCollection::Entry& e : progress.fields) {
    times.push_back(e.time);
    files += e.file + "\n";
  }
  c.add("run.fields_times", times);
  c.add_text("run.fields_files", files);
  return c;
}

namespace {

InputError wrong_size(const io::CheckpointFile& c, const char* name, std::size_t got,
                      std::size_t want) {
  return InputError(
      fmt::format("checkpoint record '{}' has {} values, this case needs {}", name, got, want),
      {c.source(), 0, 0});
}

template <class Values>
Values sized(const io::CheckpointFile& c, const char* name, Values values, std::size_t want) {
  if (values.size() != want) throw wrong_size(c, name, values.size(), want);
  return values;
}

}  // namespace

void restore_fluid_solver_records(const io::CheckpointFile& c, fluid::FluidSolver& fluid) {
  const auto sized = [&](const char* name, auto values, std::size_t want) {
    return app::sized(c, name, std::move(values), want);
  };
  fluid::FluidState s = fluid.state();
  for_each_array(s, Reader{c});
  const std::vector<Real> clock = sized("fluid.clock", c.reals("fluid.clock"), 3);
  const std::vector<std::int64_t> counters =
      sized("fluid.counters", c.integers("fluid.counters"), 2);
  s.time = clock[0];
  s.dt_old = clock[1];
  s.history = static_cast<int>(counters[0]);
  s.step_index = static_cast<long>(counters[1]);
  const std::vector<Real> jump =
      sized("fluid.porous_jump", c.reals("fluid.porous_jump"), fluid.porous_jump_values().size());
  std::vector<Vec3> momentum_grad_p;
  Reader{c}("fluid.momentum_grad_p", momentum_grad_p, false);
  fluid.restore(s, jump, clock[2], momentum_grad_p);
}

void restore_pump_records(const io::CheckpointFile& c,
                          const std::vector<fluid::PumpCurveInlet*>& inlets) {
  const std::size_t n_pumps = inlets.size();
  const std::vector<Real> pumps = sized(c, "pump.history", c.reals("pump.history"), 5 * n_pumps);
  const std::vector<std::int64_t> updates =
      sized(c, "pump.updates", c.integers("pump.updates"), n_pumps);
  for (std::size_t k = 0; k < n_pumps; ++k) {
    const Real* h = &pumps[5 * k];
    inlets[k]->restore({h[0], h[1], h[2], h[3], h[4], static_cast<long>(updates[k])});
  }
}

void restore_valve_records(const io::CheckpointFile& c, const std::vector<fluid::Valve*>& valves,
                           fluid::FluidSolver& fluid) {
  if (valves.empty()) return;  // a checkpoint without valves may predate these records
  const std::size_t n = valves.size();
  const std::vector<std::int64_t> state = sized(c, "valve.state", c.integers("valve.state"), 2 * n);
  const std::vector<Real> readings = sized(c, "valve.readings", c.reals("valve.readings"), 2 * n);
  std::size_t n_events = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if ((state[2 * k] != 0 && state[2 * k] != 1) || state[2 * k + 1] < 0)
      throw InputError(fmt::format("checkpoint record 'valve.state': valve {} has state {} and {} "
                                   "events (a state is 0 or 1, the events >= 0)",
                                   k, state[2 * k], state[2 * k + 1]),
                       {c.source(), 0, 0});
    n_events += static_cast<std::size_t>(state[2 * k + 1]);
  }
  const std::vector<Real> events = sized(c, "valve.events", c.reals("valve.events"), 2 * n_events);
  std::size_t e = 0;
  for (std::size_t k = 0; k < n; ++k) {
    fluid::Valve::History h;
    h.open = state[2 * k] == 1;
    h.pressure_difference = readings[2 * k];
    h.flow_rate = readings[2 * k + 1];
    for (std::int64_t j = 0; j < state[2 * k + 1]; ++j, ++e)
      h.events.push_back({events[2 * e], events[2 * e + 1] != 0.0});
    valves[k]->restore(h, fluid);
  }
}

FluidRunProgress restore_fluid_checkpoint(const io::CheckpointFile& c, const FluidSetup& setup,
                                          fluid::FluidSolver& fluid) {
  check_fluid_checkpoint(c, setup);
  const auto sized = [&](const char* name, auto values, std::size_t want) {
    return app::sized(c, name, std::move(values), want);
  };
  restore_fluid_solver_records(c, fluid);
  std::vector<fluid::PumpCurveInlet*> pumps;
  for (const auto& pump : setup.pumps) pumps.push_back(pump.get());
  restore_pump_records(c, pumps);
  std::vector<fluid::Valve*> valves;
  for (const auto& valve : setup.valves) valves.push_back(valve.get());
  restore_valve_records(c, valves, fluid);

  FluidRunProgress progress;
  const std::vector<std::int64_t> run = sized("run.progress", c.integers("run.progress"), 2);
  progress.step = run[0];
  progress.series_rows = run[1];
  progress.monitor_recordings =
      sized("run.monitor_rows", c.integers("run.monitor_rows"), setup.monitors.size());
  const std::vector<Real> times = c.reals("run.fields_times");
  std::istringstream files(c.text("run.fields_files"));
  std::string file;
  for (const Real t : times) {
    if (!std::getline(files, file))
      throw wrong_size(c, "run.fields_files", progress.fields.size(), times.size());
    progress.fields.push_back({t, 0, file});
  }
  return progress;
}

}  // namespace frazil::app
