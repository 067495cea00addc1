// Monitor figures (see monitor_figures.hpp).

#include "render/monitor_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "render/series_plot.hpp"

namespace frazil::render {

namespace fs = std::filesystem;

std::vector<std::vector<std::size_t>> groups_by_unit(const std::vector<std::string>& units) {
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::string> seen;
  for (std::size_t k = 0; k < units.size(); ++k) {
    const auto it = std::find(seen.begin(), seen.end(), units[k]);
    if (it == seen.end()) {
      seen.push_back(units[k]);
      groups.push_back({k});
    } else {
      groups[static_cast<std::size_t>(it - seen.begin())].push_back(k);
    }
  }
  return groups;
}

namespace {

bool same(const std::vector<std::string>& a, std::initializer_list<const char*> b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}

// The unit of a probe column "<field>_<i>", or "" for another name.
std::string probe_unit(const std::string& name) {
  const std::size_t bar = name.rfind('_');
  if (bar == std::string::npos || bar + 1 >= name.size()) return "";
  if (!std::all_of(name.begin() + static_cast<long>(bar) + 1, name.end(),
                   [](char c) { return c >= '0' && c <= '9'; })) {
    return "";
  }
  const std::string field = name.substr(0, bar);
  if (field == "ux" || field == "uy" || field == "uz") return "m/s";
  if (field == "pressure") return "Pa";
  return "";
}

// Whether `names` starts with `head` and the rest are the size-class columns <count>_r.. then
// <mass>_r.., as many of each.
bool with_classes(const std::vector<std::string>& names, std::initializer_list<const char*> head,
                  const char* count, const char* mass) {
  if (names.size() < head.size() || !std::equal(head.begin(), head.end(), names.begin()))
    return false;
  const std::size_t rest = names.size() - head.size();
  if (rest % 2 != 0) return false;
  for (std::size_t k = 0; k < rest / 2; ++k) {
    if (!parse_size_class_column(names[head.size() + k], count) ||
        !parse_size_class_column(names[head.size() + rest / 2 + k], mass))
      return false;
  }
  return true;
}

// The units and groups of the size-class columns after `head` columns.
void add_classes(MonitorFigureSpec& s, std::size_t head, const std::string& mass_unit) {
  const std::size_t n = (s.columns.size() - head) / 2;
  if (n == 0) return;
  std::vector<std::size_t> counts, masses;
  for (std::size_t k = 0; k < n; ++k) {
    s.units.push_back("-");
    counts.push_back(head + k);
  }
  for (std::size_t k = 0; k < n; ++k) {
    s.units.push_back(mass_unit);
    masses.push_back(head + n + k);
  }
  s.groups.push_back(counts);
  s.groups.push_back(masses);
}

}  // namespace

std::string size_class_column(const std::string& prefix, double lo, double hi) {
  return fmt::format("{}_r{:g}_{:g}um", prefix, 1e6 * lo, 1e6 * hi);
}

std::optional<std::pair<double, double>> parse_size_class_column(const std::string& name,
                                                                 const std::string& prefix) {
  const std::string head = prefix + "_r";
  if (!name.starts_with(head) || !name.ends_with("um")) return std::nullopt;
  const std::string body = name.substr(head.size(), name.size() - head.size() - 2);
  const std::size_t bar = body.find('_');
  if (bar == std::string::npos) return std::nullopt;
  const std::string a = body.substr(0, bar), b = body.substr(bar + 1);
  char* end = nullptr;
  const double lo = std::strtod(a.c_str(), &end);
  if (a.empty() || *end != '\0') return std::nullopt;
  const double hi = std::strtod(b.c_str(), &end);
  if (b.empty() || *end != '\0') return std::nullopt;
  return std::pair{1e-6 * lo, 1e-6 * hi};
}

MonitorFigureSpec monitor_figure_spec(const std::vector<std::string>& names, int dim) {
  const bool plane = dim == 2;
  const std::string force = plane ? "N/m" : "N";
  const std::string flow = plane ? "m²/s" : "m³/s";
  MonitorFigureSpec s;
  s.columns = names;
  const std::string mass = plane ? "kg/m" : "kg";
  if (with_classes(
          names,
          {"captured", "captured_mass", "thickness_mean", "thickness_max", "covered_fraction",
           "solid_fraction", "fuel_fraction", "pressure_difference", "zone_force"},
          "captured", "captured_mass")) {
    s.units = {"-", mass, "m", "m", "-", "-", "-", "Pa", force};
    s.groups = {{0}, {1}, {2, 3}, {4, 5, 6}, {7}, {8}};
    add_classes(s, 9, mass);
  } else if (with_classes(names, {"passed", "returned", "passed_mass", "returned_mass"}, "passed",
                          "passed_mass")) {
    s.units = {"-", "-", mass, mass};
    s.groups = {{0, 1}, {2, 3}};
    add_classes(s, 4, mass);
  } else if (same(names,
                  {"fx", "fy", "fz", "cd", "cl", "fx_p", "fy_p", "fz_p", "fx_v", "fy_v", "fz_v"})) {
    s.units = {force, force, force, "-", "-", force, force, force, force, force, force};
    s.groups = {{0, 1, 2}, {3, 4}};
  } else if (same(names, {"dp"})) {
    s.units = {"Pa"};
  } else if (same(names, {"q"})) {
    s.units = {flow};
  } else if (same(names, {"open", "pressure_difference", "flow_rate"})) {
    s.units = {"-", "Pa", flow};
  } else if (same(names, {"velocity_l2", "velocity_l2_relative", "velocity_max", "pressure_l2",
                          "pressure_max"})) {
    s.units = {"m/s", "-", "m/s", "Pa", "Pa"};
    s.groups = {{0, 2}, {3, 4}};
  } else {
    for (const std::string& n : names) s.units.push_back(probe_unit(n));
  }
  if (s.groups.empty()) s.groups = groups_by_unit(s.units);
  return s;
}

std::vector<fs::path> draw_monitor_figures(const CsvTable& table, const std::string& name,
                                           const MonitorFigureSpec& spec, const fs::path& directory,
                                           const FigureOptions& options, bool steady) {
  std::vector<fs::path> files;
  if (table.n_rows() == 0) return files;
  fs::create_directories(directory);
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    SeriesPlot plot;
    plot.title = fmt::format("monitor {}", name);
    if (steady) {
      plot.x_label = "Iteration";
      plot.x_unit = "";
    }
    plot.y_unit = spec.units[spec.groups[g].front()];
    bool finite = false;
    for (const std::size_t k : spec.groups[g]) {
      plot.series.push_back(series_from_table(table, "time", spec.columns[k], spec.columns[k]));
      for (const double y : plot.series.back().y) finite = finite || std::isfinite(y);
    }
    if (!finite) continue;  // nothing to draw
    plot.y_label = spec.groups[g].size() == 1 ? spec.columns[spec.groups[g].front()] : "";
    const fs::path file =
        directory / fmt::format("monitor_{}{}.{}", name,
                                spec.groups.size() > 1 ? fmt::format("_{}", g + 1) : std::string(),
                                extension(options.format));
    render_series_plot(file, plot, options);
    files.push_back(file);
  }
  return files;
}

}  // namespace frazil::render
