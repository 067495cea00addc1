// The clogging report's content, from a results folder (see clogging_report.hpp).

#include "app/report/clogging_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "core/error.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtk_reader.hpp"
#include "render/csv_table.hpp"
#include "render/monitor_figures.hpp"
#include "render/vtk_snapshot.hpp"

namespace frazil::app {

namespace fs = std::filesystem;

namespace {

struct MonitorTable {
  std::string name;
  render::CsvTable table;
};

std::vector<MonitorTable> monitor_tables(const fs::path& results) {
  std::vector<MonitorTable> out;
  const fs::path dir = results / "monitors";
  if (!fs::is_directory(dir)) return out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) out.push_back({f.stem().string(), render::CsvTable::read(f)});
  return out;
}

bool has_columns(const render::CsvTable& t, std::initializer_list<const char*> names) {
  return std::all_of(names.begin(), names.end(), [&](const char* n) { return t.has(n); });
}

TimeSeries series_of(const render::CsvTable& t, const char* column, std::string label,
                     std::string unit, std::string source) {
  TimeSeries s{std::move(label), std::move(unit), std::move(source), {}, {}};
  const auto time = t.column("time");
  const auto y = t.column(column);
  s.t.assign(time.begin(), time.end());
  s.y.assign(y.begin(), y.end());
  return s;
}

std::optional<double> last_of(const render::CsvTable& t, const char* column) {
  if (!t.has(column) || t.n_rows() == 0) return std::nullopt;
  return t.column(column).back();
}

double number_or(const ResolvedCase& c, const std::string& section, const char* key,
                 double fallback) {
  const std::string v = c.text(section, key);
  if (v.empty()) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  return end != v.c_str() ? x : fallback;
}

// The section describing the injected ice: [injection] (the filter case) or the first
// [injector.<name>].
std::string ice_section(const ResolvedCase& c) {
  if (c.find("injection")) return "injection";
  const auto injectors = c.family("injector");
  return injectors.empty() ? std::string() : injectors.front()->name;
}

std::optional<CapturedIce> captured_ice(const fs::path& results, const ResolvedCase& c) {
  const fs::path pvd = results / "particles.pvd";
  if (!fs::exists(pvd)) return std::nullopt;
  const std::vector<io::PvdEntry> entries = io::read_pvd(pvd);
  if (entries.empty()) return std::nullopt;
  const io::PvdEntry& last = entries.back();
  const io::VtkDataSet cloud = io::read_vtk_xml(last.file);
  CapturedIce ice;
  ice.time = last.time;
  ice.file = fs::relative(last.file, results).generic_string();
  ice.particles = static_cast<long>(cloud.points.size());
  const std::string section = ice_section(c);
  ice.ice_density = number_or(c, section, "ice_density", 917.0);
  ice.porosity = number_or(c, section, "porosity", 0.5);
  const io::VtkArray* radius = cloud.find_point_array("radius");
  const io::VtkArray* state = cloud.find_point_array("state");
  if (!radius || !state) {
    throw InputError("particles file has no 'radius' or 'state' array",
                     SourceLocation{last.file.string(), 0, 0});
  }
  double lo = number_or(c, section, "r_min", NAN), hi = number_or(c, section, "r_max", NAN);
  if (!(lo < hi) && !radius->values.empty()) {
    lo = *std::min_element(radius->values.begin(), radius->values.end());
    hi = *std::max_element(radius->values.begin(), radius->values.end());
  }
  if (!(lo < hi)) hi = lo * (1.0 + 1e-9) + 1e-12;
  ice.classes =
      size_classes(radius->values, state->values, lo, hi, 5, ice.ice_density, ice.porosity);
  for (const SizeClass& k : ice.classes) {
    ice.captured += k.count;
    ice.mass += k.mass;
  }
  return ice;
}

// The size classes of a monitor's last row: the columns <count>_r.. with their <mass>_r...
std::vector<MonitorClass> monitor_classes(const render::CsvTable& t, const std::string& count,
                                          const std::string& mass) {
  std::vector<MonitorClass> out;
  if (t.n_rows() == 0) return out;
  for (const std::string& name : t.names()) {
    const auto edges = render::parse_size_class_column(name, count);
    if (!edges) continue;
    const std::string mass_name = mass + name.substr(count.size());
    MonitorClass k;
    k.r_lo = edges->first;
    k.r_hi = edges->second;
    k.count = t.column(name).back();
    k.mass = t.has(mass_name) ? t.column(mass_name).back() : NAN;
    out.push_back(k);
  }
  return out;
}

// y(t) of a series at time x, linear between its points; NaN outside its range.
double interpolate(const TimeSeries& s, double x) {
  if (s.t.empty() || x < s.t.front() || x > s.t.back()) return NAN;
  const auto hi = std::lower_bound(s.t.begin(), s.t.end(), x);
  const std::size_t k = static_cast<std::size_t>(hi - s.t.begin());
  if (s.t[k] == x || k == 0) return s.y[k];
  const double w = (x - s.t[k - 1]) / (s.t[k] - s.t[k - 1]);
  return s.y[k - 1] + w * (s.y[k] - s.y[k - 1]);
}

}  // namespace

std::vector<SizeClass> size_classes(const std::vector<double>& radius,
                                    const std::vector<double>& state, double r_lo, double r_hi,
                                    int n, double ice_density, double porosity) {
  std::vector<SizeClass> classes(static_cast<std::size_t>(n));
  const double width = (r_hi - r_lo) / n;
  for (int k = 0; k < n; ++k) {
    classes[k].r_lo = r_lo + k * width;
    classes[k].r_hi = k + 1 == n ? r_hi : r_lo + (k + 1) * width;
  }
  for (std::size_t p = 0; p < radius.size() && p < state.size(); ++p) {
    if (state[p] != 1.0) continue;
    const double r = radius[p];
    const int k = std::clamp(static_cast<int>(std::floor((r - r_lo) / width)), 0, n - 1);
    classes[k].count += 1;
    classes[k].mass += ice_density * (1.0 - porosity) * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  return classes;
}

CloggingReport gather_clogging_report(const fs::path& results) {
  if (!fs::is_directory(results)) {
    throw InputError("results folder does not exist", SourceLocation{results.string(), 0, 0});
  }
  CloggingReport r;
  r.results = results;
  if (auto c = read_resolved_case(results / "case.toml")) r.kase = std::move(*c);
  r.name = r.kase.text("case", "name", results.filename().string());
  r.solver = r.kase.text("case", "solver", "?");
  r.description = r.kase.text("case", "description");
  const fs::path fields = results / "fields.pvd";
  if (fs::exists(fields)) {
    const auto entries = io::read_pvd(fields);
    if (!entries.empty()) {
      r.dim = render::is_3d_grid(io::read_vtk_xml(entries.back().file)) ? 3 : 2;
    }
  }
  const std::string flow_unit = r.dim == 2 ? "m²/s" : "m³/s";
  std::optional<render::CsvTable> series;
  if (fs::exists(results / "series.csv")) series = render::CsvTable::read(results / "series.csv");
  const std::vector<MonitorTable> monitors = monitor_tables(results);
  if (!series && monitors.empty()) {
    throw InputError("nothing to report: no series.csv and no monitors/*.csv",
                     SourceLocation{results.string(), 0, 0});
  }
  if (series && series->has("time") && series->n_rows() > 0) {
    r.end_time = series->column("time").back();
  }

  // Δp and Q: series.csv's columns, else the first pressure_difference / flow_rate monitor.
  if (series && has_columns(*series, {"time", "pressure_drop"})) {
    r.pressure_drop = series_of(*series, "pressure_drop", "pressure drop Δp", "Pa", "series.csv");
  }
  if (series && has_columns(*series, {"time", "flow_rate"})) {
    r.flow_rate = series_of(*series, "flow_rate", "flow rate Q", flow_unit, "series.csv");
  }
  for (const MonitorTable& m : monitors) {
    const std::vector<std::string>& names = m.table.names();
    const std::string source = "monitors/" + m.name + ".csv";
    if (!r.pressure_drop && names == std::vector<std::string>{"time", "dp"}) {
      r.pressure_drop = series_of(m.table, "dp", "pressure drop Δp", "Pa", source);
    }
    if (!r.flow_rate && names == std::vector<std::string>{"time", "q"}) {
      r.flow_rate = series_of(m.table, "q", "flow rate Q", flow_unit, source);
    }
    if (m.table.n_rows() > 0) r.end_time = std::max(r.end_time, m.table.column("time").back());
  }

  // Valves: the first row after which the valve is open; the flow split of the last row.
  for (const MonitorTable& m : monitors) {
    if (m.table.names() !=
        std::vector<std::string>{"time", "open", "pressure_difference", "flow_rate"}) {
      continue;
    }
    ValveReport v;
    v.name = m.name;
    const auto time = m.table.column("time");
    const auto open = m.table.column("open");
    for (std::size_t k = 0; k < open.size(); ++k) {
      if (open[k] == 1.0) {
        v.opened_at = time[k];
        break;
      }
    }
    v.open_at_end = !open.empty() && open.back() == 1.0;
    v.valve_flow = m.table.n_rows() ? m.table.column("flow_rate").back() : 0.0;
    if (r.flow_rate && !r.flow_rate->y.empty()) {
      v.total_flow = r.flow_rate->y.back();
      v.filter_flow = *v.total_flow - v.valve_flow;
    }
    for (std::size_t k = 0; k < open.size(); ++k) {
      const bool was_open = k > 0 && open[k - 1] == 1.0, is_open = open[k] == 1.0;
      if (is_open != was_open) v.events.push_back({time[k], is_open});
    }
    const auto q = m.table.column("flow_rate");
    v.t.assign(time.begin(), time.end());
    v.valve_q.assign(q.begin(), q.end());
    if (r.flow_rate && !r.flow_rate->y.empty())
      for (const double t : v.t) v.total_q.push_back(interpolate(*r.flow_rate, t));
    r.valves.push_back(v);
  }

  // The ice through the filter and valve zones: each passage monitor's last row.
  for (const MonitorTable& m : monitors) {
    if (!has_columns(m.table, {"time", "passed", "returned", "passed_mass", "returned_mass"}) ||
        m.table.n_rows() == 0)
      continue;
    PassageReport p;
    p.name = m.name;
    p.zone = r.kase.text("monitor." + m.name, "zone");
    p.valve = !p.zone.empty() && r.kase.text("zone." + p.zone, "type") == "valve";
    p.passed = *last_of(m.table, "passed");
    p.returned = *last_of(m.table, "returned");
    p.passed_mass = *last_of(m.table, "passed_mass");
    p.returned_mass = *last_of(m.table, "returned_mass");
    p.classes = monitor_classes(m.table, "passed", "passed_mass");
    r.passages.push_back(p);
  }

  // The deposit: series.csv's columns (the filter case), then each deposit monitor.
  if (series && series->has("deposit_thickness")) {
    DepositReport d;
    d.source = "series.csv";
    d.thickness = last_of(*series, "deposit_thickness");
    d.fuel_fraction = last_of(*series, "deposit_fuel_fraction");
    d.captured = last_of(*series, "captured");
    r.deposits.push_back(d);
  }
  for (const MonitorTable& m : monitors) {
    if (!has_columns(m.table, {"captured", "captured_mass", "thickness_mean", "fuel_fraction"})) {
      continue;
    }
    DepositReport d;
    d.source = "monitor " + m.name;
    d.thickness = last_of(m.table, "thickness_mean");
    d.thickness_max = last_of(m.table, "thickness_max");
    d.fuel_fraction = last_of(m.table, "fuel_fraction");
    d.captured = last_of(m.table, "captured");
    d.captured_mass = last_of(m.table, "captured_mass");
    d.classes = monitor_classes(m.table, "captured", "captured_mass");
    r.deposits.push_back(d);
  }
  r.ice = captured_ice(results, r.kase);
  return r;
}

}  // namespace frazil::app
