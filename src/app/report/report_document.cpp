// The clogging report's blocks and figures (see report_document.hpp).

#include "app/report/report_document.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "render/results_figures.hpp"
#include "render/series_plot.hpp"

namespace frazil::app {

namespace fs = std::filesystem;

namespace {

// "Velocity magnitude" -> "velocity magnitude" (ASCII capitals only).
std::string lower_first(std::string s) {
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = static_cast<char>(s[0] - 'A' + 'a');
  return s;
}

std::string num(double v) {
  return fmt::format("{:.4g}", v);
}
std::string num(const std::optional<double>& v) {
  return v ? num(*v) : "–";
}

ReportBlock heading(std::string text) {
  return {ReportBlock::Kind::heading, std::move(text), {}, {}, {}, {}};
}
ReportBlock paragraph(std::string text) {
  return {ReportBlock::Kind::paragraph, std::move(text), {}, {}, {}, {}};
}
ReportBlock table(std::string id, std::vector<std::string> header,
                  std::vector<std::vector<std::string>> rows) {
  return {ReportBlock::Kind::table, {}, std::move(header), std::move(rows), std::move(id), {}};
}

// One row per set key of a section: key, value, unit.
std::vector<std::vector<std::string>> key_rows(const ResolvedSection& s) {
  std::vector<std::vector<std::string>> rows;
  for (const ResolvedKey& k : s.keys) {
    if (!k.is_default) rows.push_back({s.name + "." + k.key, k.value, k.unit});
  }
  return rows;
}

// One row per table of a family: name, type, its other set keys.
std::vector<std::vector<std::string>> family_rows(const ResolvedCase& c, const char* family) {
  std::vector<std::vector<std::string>> rows;
  for (const ResolvedSection* s : c.family(family)) {
    std::string settings;
    for (const ResolvedKey& k : s->keys) {
      if (k.is_default || k.key == "type") continue;
      settings += (settings.empty() ? "" : ", ") + k.key + " = " + k.value +
                  (k.unit.empty() || k.unit == "-" ? "" : " " + k.unit);
    }
    rows.push_back(
        {s->name.substr(std::string(family).size() + 1), c.text(s->name, "type", "–"), settings});
  }
  return rows;
}

void add_series_figure(const TimeSeries& s, const std::string& stem, const std::string& title,
                       const CloggingReport& r, const render::FigureOptions& o,
                       std::vector<ReportBlock>& out) {
  render::SeriesPlot plot;
  plot.title = title + " — " + r.name;
  plot.y_label = s.label;
  plot.y_unit = s.unit;
  render::Series line;
  line.label = s.label;
  line.x = s.t;
  line.y = s.y;
  plot.series.push_back(line);
  const fs::path rel = fs::path("report") / (stem + ".png");
  render::render_series_plot(r.results / rel, plot, o);
  ReportBlock b{ReportBlock::Kind::figure,
                fmt::format("{} against time ({})", title, s.source),
                {},
                {},
                stem,
                rel};
  out.push_back(b);
}

}  // namespace

std::vector<ReportBlock> draw_report_figures(const CloggingReport& r,
                                             const render::FigureOptions& options) {
  render::FigureOptions o = options;
  o.format = render::ImageFormat::png;
  fs::create_directories(r.results / "report");
  std::vector<ReportBlock> out;
  if (r.pressure_drop)
    add_series_figure(*r.pressure_drop, "pressure_drop", "Pressure drop", r, o, out);
  if (r.flow_rate) add_series_figure(*r.flow_rate, "flow_rate", "Flow rate", r, o, out);
  for (const ValveReport& v : r.valves) {
    if (v.t.empty()) continue;
    render::SeriesPlot plot;
    plot.title = "Flow split, valve " + v.name + " — " + r.name;
    plot.y_label = "Flow rate";
    plot.y_unit = r.dim == 2 ? "m²/s" : "m³/s";
    render::Series bypass{"by-pass (valve " + v.name + ")", v.t, v.valve_q, 0, {}, false};
    if (!v.total_q.empty()) {
      render::Series filter{"filter (total − by-pass)", v.t, {}, 0, {}, false};
      for (std::size_t k = 0; k < v.t.size(); ++k) filter.y.push_back(v.total_q[k] - v.valve_q[k]);
      plot.series.push_back(std::move(filter));
    }
    plot.series.push_back(std::move(bypass));
    if (!v.total_q.empty()) plot.series.push_back({"total", v.t, v.total_q, 0, {}, true});
    const std::string stem = "flow_split_" + v.name;
    const fs::path rel = fs::path("report") / (stem + ".png");
    render::render_series_plot(r.results / rel, plot, o);
    out.push_back({ReportBlock::Kind::figure,
                   fmt::format("Flow split between the filter and the by-pass (valve {}) "
                               "against time (monitors/{}.csv{})",
                               v.name, v.name,
                               v.total_q.empty() ? ""
                                                 : ", the filter's the total flow rate " +
                                                       r.flow_rate->source + " less the valve's"),
                   {},
                   {},
                   stem,
                   rel});
  }
  if (fs::exists(r.results / "fields.pvd") || fs::exists(r.results / "particles.pvd")) {
    render::ResultsPlotOptions maps;
    maps.figures.figure = o;
    maps.figures.case_name = r.name;
    maps.figures.series = false;
    maps.figures.maps = false;
    maps.out_dir = r.results / "report";
    maps.monitors = false;
    const render::ResultsPlot drawn = render::plot_results(r.results, maps);
    for (const fs::path& f : drawn.files) {
      const std::string stem = f.stem().string();
      const auto map = std::find_if(drawn.deposit_maps.begin(), drawn.deposit_maps.end(),
                                    [&](const render::DepositMap& m) { return m.figure == f; });
      if (map != drawn.deposit_maps.end()) {
        const std::string caption = fmt::format(
            "Deposit thickness on the zone of monitor {} at t = {:.4g} s ({}): mean {:.4g} mm "
            "over the zone, the monitor's thickness_mean, max {:.4g} mm",
            map->name, map->time, fs::relative(map->pvd, r.results).generic_string(),
            1e3 * map->mean, 1e3 * map->max);
        out.push_back(
            {ReportBlock::Kind::figure, caption, {}, {}, stem, fs::relative(f, r.results)});
        continue;
      }
      const std::string at = drawn.snapshot_times.empty()
                                 ? std::string()
                                 : fmt::format(" at t = {:.4g} s", drawn.snapshot_times.back());
      const std::string cut = drawn.plane ? ", cut " + drawn.plane->description : "";
      std::string fields;
      for (const std::string& f : drawn.fields) {
        const std::string t = render::field_presentation(f).title;
        fields += fields.empty() ? t : " and " + lower_first(t);
      }
      std::string caption =
          stem == "fields_panel" ? fields + at + cut : "Particles and contact forces" + at + cut;
      out.push_back({ReportBlock::Kind::figure, caption, {}, {}, stem, fs::relative(f, r.results)});
    }
  }
  return out;
}

std::vector<ReportBlock> report_document(const CloggingReport& r,
                                         const std::vector<ReportBlock>& figures) {
  std::vector<ReportBlock> d;
  d.push_back(paragraph(fmt::format("Case {} ({} solver{}), {} run to t = {:.4g} s; results in {}.",
                                    r.name, r.solver, r.dim == 2 ? ", 2D" : ", 3D",
                                    r.description.empty() ? "" : "“" + r.description + "”,",
                                    r.end_time, r.results.filename().string())));

  d.push_back(heading("The case"));
  std::vector<std::vector<std::string>> setup;
  for (const char* s :
       {"case", "mesh", "time", "fluid", "inlet", "filter", "injection", "coupling"}) {
    if (const ResolvedSection* sec = r.kase.find(s)) {
      for (auto& row : key_rows(*sec)) setup.push_back(std::move(row));
    }
  }
  if (!setup.empty()) d.push_back(table("case", {"key", "value", "unit"}, setup));
  for (const auto& [family, title] :
       std::vector<std::pair<const char*, const char*>>{{"boundary", "Boundaries"},
                                                        {"zone", "Zones"},
                                                        {"injector", "Injectors"},
                                                        {"monitor", "Monitors"}}) {
    auto rows = family_rows(r.kase, family);
    if (rows.empty()) continue;
    d.push_back(paragraph(std::string(title) + ":"));
    d.push_back(table(family, {"name", "type", "settings"}, rows));
  }

  d.push_back(heading("Pressure drop and flow rate"));
  std::vector<std::vector<std::string>> flow;
  for (const std::optional<TimeSeries>* s : {&r.pressure_drop, &r.flow_rate}) {
    if (!*s || (*s)->y.empty()) continue;
    const TimeSeries& x = **s;
    flow.push_back({x.label, num(x.y.front()), num(x.y.back()), x.unit, x.source});
  }
  if (flow.empty()) {
    d.push_back(paragraph("The run recorded neither a pressure drop nor a flow rate."));
  } else {
    d.push_back(table("flow", {"quantity", "first step", "last step", "unit", "from"}, flow));
  }

  d.push_back(heading("By-pass valve"));
  if (r.valves.empty()) {
    d.push_back(paragraph("No valve: the case has no valve monitor."));
  } else {
    std::vector<std::vector<std::string>> rows;
    for (const ValveReport& v : r.valves) {
      const std::string opened =
          v.opened_at ? fmt::format("opened at t = {:.4g} s", *v.opened_at) : "did not open";
      const auto share = [&](double q) {
        return v.total_flow && *v.total_flow != 0.0
                   ? fmt::format("{} ({:.1f} %)", num(q), 100.0 * q / *v.total_flow)
                   : num(q);
      };
      rows.push_back({v.name, opened, v.open_at_end ? "open" : "shut",
                      v.filter_flow ? share(*v.filter_flow) : "–", share(v.valve_flow),
                      num(v.total_flow)});
    }
    d.push_back(table("valves",
                      {"valve", "time to by-pass opening", "at the end", "filter flow",
                       "by-pass flow", "total flow"},
                      rows));
    std::vector<std::vector<std::string>> events;
    for (const ValveReport& v : r.valves)
      for (const ValveEvent& e : v.events)
        events.push_back(
            {v.name, e.opened ? "opened" : "re-seated", fmt::format("{:.4g}", e.time)});
    if (events.empty()) {
      d.push_back(paragraph("No valve opened during the run."));
    } else {
      d.push_back(paragraph(
          "Every opening and re-seating (the end of the step after which the valve changed):"));
      d.push_back(table("valve_events", {"valve", "event", "t [s]"}, events));
    }
  }

  d.push_back(heading("Ice through the by-pass and the filters"));
  if (r.passages.empty()) {
    d.push_back(
        paragraph("No passage monitor: the run did not count the particles crossing its "
                  "filter or valve zones."));
  } else {
    const std::string unit = r.dim == 2 ? "kg/m" : "kg";
    std::vector<std::vector<std::string>> rows, classes;
    for (const PassageReport& p : r.passages) {
      const std::string zone =
          p.zone.empty() ? "–" : p.zone + (p.valve ? " (valve: the by-pass)" : " (filter)");
      rows.push_back(
          {p.name, zone, num(p.passed), num(p.passed_mass), num(p.returned), num(p.returned_mass)});
      for (const MonitorClass& k : p.classes) {
        classes.push_back(
            {p.name, fmt::format("{:.1f} – {:.1f}", 1e6 * k.r_lo, 1e6 * k.r_hi), num(k.count),
             num(k.mass),
             p.passed_mass > 0 ? fmt::format("{:.1f}", 100.0 * k.mass / p.passed_mass) : "–"});
      }
    }
    d.push_back(
        paragraph("The particles that crossed each zone downstream since the start, and "
                  "back upstream (passage monitors, their last row):"));
    d.push_back(table("passages",
                      {"monitor", "zone", "passed", "passed ice [" + unit + "]", "returned",
                       "returned ice [" + unit + "]"},
                      rows));
    if (!classes.empty()) {
      d.push_back(paragraph("Passed downstream by size class:"));
      d.push_back(
          table("passage_classes",
                {"monitor", "radius [µm]", "passed", "ice [" + unit + "]", "share of mass [%]"},
                classes));
    }
  }

  d.push_back(heading("Captured ice by size class"));
  if (!r.ice) {
    d.push_back(paragraph("No particles: the run wrote no particles.pvd."));
  } else {
    const CapturedIce& ice = *r.ice;
    d.push_back(paragraph(fmt::format(
        "{} of the {} particles in {} (t = {:.4g} s) are captured (state 1): {:.4g} kg of ice, "
        "each particle counted as the sphere it stands for, ρ_ice (1 − ε_p) 4/3 π r³ with ρ_ice = "
        "{} kg/m³ and ε_p = {}.",
        ice.captured, ice.particles, ice.file, ice.time, ice.mass, num(ice.ice_density),
        num(ice.porosity))));
    std::vector<std::vector<std::string>> rows;
    for (const SizeClass& k : ice.classes) {
      rows.push_back({fmt::format("{:.1f} – {:.1f}", 1e6 * k.r_lo, 1e6 * k.r_hi),
                      std::to_string(k.count), fmt::format("{:.4g}", k.mass),
                      ice.mass > 0 ? fmt::format("{:.1f}", 100.0 * k.mass / ice.mass) : "–"});
    }
    rows.push_back({"all", std::to_string(ice.captured), fmt::format("{:.4g}", ice.mass),
                    ice.mass > 0 ? "100.0" : "–"});
    d.push_back(
        table("size_classes", {"radius [µm]", "captured", "mass [kg]", "share of mass [%]"}, rows));
  }

  d.push_back(heading("Deposit"));
  if (r.deposits.empty()) {
    d.push_back(
        paragraph("No deposit record: no deposit columns in series.csv, no deposit "
                  "monitor."));
  } else {
    std::vector<std::vector<std::string>> rows;
    for (const DepositReport& x : r.deposits) {
      rows.push_back({x.source, num(x.captured), num(x.captured_mass), num(x.thickness),
                      num(x.thickness_max), num(x.fuel_fraction)});
    }
    d.push_back(table("deposit",
                      {"from", "captured", "captured mass [kg, kg/m in 2D]", "thickness [m]",
                       "max thickness [m]", "fuel fraction [–]"},
                      rows));
    std::vector<std::vector<std::string>> classes;
    for (const DepositReport& x : r.deposits) {
      for (const MonitorClass& k : x.classes) {
        const double total = x.captured_mass.value_or(0.0);
        classes.push_back({x.source, fmt::format("{:.1f} – {:.1f}", 1e6 * k.r_lo, 1e6 * k.r_hi),
                           num(k.count), num(k.mass),
                           total > 0 ? fmt::format("{:.1f}", 100.0 * k.mass / total) : "–"});
      }
    }
    if (!classes.empty()) {
      d.push_back(paragraph("Captured mass by size class (the deposit monitors' last row):"));
      d.push_back(
          table("deposit_classes",
                {"from", "radius [µm]", "captured", "mass [kg, kg/m in 2D]", "share of mass [%]"},
                classes));
    }
  }

  d.push_back(heading("Figures"));
  if (figures.empty()) d.push_back(paragraph("No figures: nothing to draw."));
  d.insert(d.end(), figures.begin(), figures.end());
  return d;
}

}  // namespace frazil::app
