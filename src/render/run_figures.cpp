#include "render/run_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.hpp"
#include "render/map_figure.hpp"
#include "render/series_plot.hpp"

namespace frazil::render {

namespace fs = std::filesystem;

FieldPresentation field_presentation(const std::string& name) {
  if (name == "solid_fraction") return {"Solid fraction", "α", "viridis", true, false};
  if (name == "velocity_magnitude") return {"Velocity magnitude", "|U|", "viridis", true, false};
  if (name == "pressure") return {"Pressure", "p", "viridis", false, false};
  if (name == "viscosity") return {"Mixture viscosity", "μ", "viridis", false, false};
  if (name == "velocity_x") return {"Axial velocity", "Uₓ", "coolwarm", false, true};
  if (name == "velocity_y") return {"Transverse velocity", "U_y", "coolwarm", false, true};
  FieldPresentation p;
  p.title = name;
  p.symbol = name;
  return p;
}

namespace {

std::string with_case(const std::string& title, const RunFigureOptions& o) {
  return o.case_name.empty() ? title : title + " — " + o.case_name;
}

std::string time_tag(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  return buf;
}

fs::path out_path(const fs::path& dir, const std::string& stem, const RunFigureOptions& o) {
  return dir / (stem + "." + extension(o.figure.format));
}

// The colour range of a field over all snapshots, so maps at different times compare.
std::optional<ColorRange> global_range(const std::vector<Snapshot>& snaps, const std::string& name,
                                       const FieldPresentation& p) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto& s : snaps) {
    if (const CellField* f = s.find_field(name)) {
      for (double v : f->values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (lo > hi) return std::nullopt;
  if (p.symmetric) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    return m > 0.0 ? std::optional<ColorRange>({-m, m}) : std::nullopt;
  }
  if (p.from_zero && lo >= 0.0) lo = 0.0;
  if (!(hi > lo)) return std::nullopt;  // constant field: let the map pick its own range
  return ColorRange{lo, hi};
}

MapFigure field_map_of(const Snapshot& s, const CellField& f, const FieldPresentation& p,
                       const std::optional<ColorRange>& range, const RunFigureOptions& o) {
  MapFigure fig;
  fig.title = with_case(p.title, o);
  fig.time = s.time;
  fig.x_label = s.x_label;
  fig.y_label = s.y_label;
  fig.mesh = &s.mesh;
  fig.values = f.values;
  fig.field.quantity = p.symbol;
  fig.field.unit = f.unit;
  fig.field.colormap = p.colormap;
  fig.field.symmetric = p.symmetric;
  fig.field.show_edges = o.show_edges;
  if (range) {
    fig.field.vmin = range->lo;
    fig.field.vmax = range->hi;
  }
  if (o.particles_on_maps && s.particles.size() > 0) {
    fig.particles = &s.particles;
    fig.particle_style.alpha = 0.6;
  }
  return fig;
}

// The particles' bounding box widened by 15% (at least 4 mean diameters), clipped to the mesh.
std::optional<std::pair<Range, Range>> particle_window(const Snapshot& s) {
  if (s.particles.size() == 0) return std::nullopt;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Range x{kInf, -kInf};
  Range y{kInf, -kInf};
  double mean_d = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const auto& c = s.particles.centre[i];
    const double r = s.particles.radius[i];
    x = {std::min(x.lo, c[0] - r), std::max(x.hi, c[0] + r)};
    y = {std::min(y.lo, c[1] - r), std::max(y.hi, c[1] + r)};
    mean_d += 2.0 * r / static_cast<double>(s.particles.size());
  }
  const double mx = std::max(0.15 * x.span(), 4.0 * mean_d);
  const double my = std::max(0.15 * y.span(), 4.0 * mean_d);
  x = {x.lo - mx, x.hi + mx};
  y = {y.lo - my, y.hi + my};
  // Not thinner than 0.3:1 either way (a pile against a filter is tall and thin).
  constexpr double kMinAspect = 0.3;
  const auto widen = [](Range r, double span) {
    const double c = 0.5 * (r.lo + r.hi);
    return Range{c - 0.5 * span, c + 0.5 * span};
  };
  if (x.span() < kMinAspect * y.span()) x = widen(x, kMinAspect * y.span());
  if (y.span() < kMinAspect * x.span()) y = widen(y, kMinAspect * x.span());
  if (s.mesh.n_cells() > 0) {
    // Shift the window inside the domain, then clip what is still outside.
    const auto fit = [](Range r, const Range& b) {
      if (r.span() >= b.span()) return b;
      if (r.lo < b.lo) r = {b.lo, b.lo + r.span()};
      if (r.hi > b.hi) r = {b.hi - r.span(), b.hi};
      return r;
    };
    x = fit(x, s.mesh.x_bounds());
    y = fit(y, s.mesh.y_bounds());
  }
  return std::make_pair(x, y);
}

void add_series_figures(const fs::path& dir, const CsvTable& t, const RunFigureOptions& o,
                        std::vector<fs::path>& written) {
  if (!t.has("time")) {
    (void)t.column("time");  // throws, listing the columns
  }
  if (t.has("pressure_drop")) {
    SeriesPlot plot;
    plot.title = with_case("Pressure drop and flow rate", o);
    plot.y_label = "Pressure drop Δp";
    plot.y_unit = "Pa";
    plot.series.push_back(series_from_table(t, "time", "pressure_drop", "pressure drop", 0));
    if (t.has("flow_rate")) {
      plot.y2_label = "Flow rate Q";
      plot.y2_unit = o.flow_rate_unit;
      plot.series.push_back(series_from_table(t, "time", "flow_rate", "flow rate", 1));
      plot.series.back().dashed = true;
    }
    const fs::path p = out_path(dir, "pressure_drop", o);
    render_series_plot(p, plot, o.figure);
    written.push_back(p);
  }
  SeriesPlot counts;
  counts.title = with_case("Particles", o);
  counts.y_label = "Number of particles";
  counts.y_unit = "";
  const std::pair<const char*, const char*> kCounts[] = {{"injected", "injected"},
                                                         {"in_domain", "in domain"},
                                                         {"captured", "captured"},
                                                         {"escaped", "escaped"}};
  for (const auto& [column, label] : kCounts) {
    if (t.has(column)) counts.series.push_back(series_from_table(t, "time", column, label));
  }
  if (!counts.series.empty()) {
    const fs::path p = out_path(dir, "particle_counts", o);
    render_series_plot(p, counts, o.figure);
    written.push_back(p);
  }
}

}  // namespace

std::vector<fs::path> draw_run_figures(const fs::path& figures_dir,
                                       const std::vector<Snapshot>& snapshots,
                                       const CsvTable* series, const RunFigureOptions& o) {
  o.figure.validate();
  std::error_code ec;
  fs::create_directories(figures_dir, ec);
  if (ec) throw RunError("cannot create " + figures_dir.string() + ": " + ec.message());
  std::vector<fs::path> written;
  if (series && o.series) add_series_figures(figures_dir, *series, o, written);

  std::vector<const Snapshot*> order;
  for (const auto& s : snapshots) order.push_back(&s);
  std::sort(order.begin(), order.end(),
            [](const Snapshot* a, const Snapshot* b) { return a->time < b->time; });

  std::vector<std::optional<ColorRange>> ranges;
  for (const auto& name : o.fields) {
    ranges.push_back(global_range(snapshots, name, field_presentation(name)));
  }

  std::vector<MapFigure> panel;
  std::size_t panel_columns = 0;
  for (std::size_t k = 0; k < o.fields.size(); ++k) {
    for (const Snapshot* s : order) {
      if (s->find_field(o.fields[k])) {
        ++panel_columns;
        break;
      }
    }
  }
  for (const Snapshot* s : order) {
    for (std::size_t k = 0; k < o.fields.size(); ++k) {
      const CellField* f = s->find_field(o.fields[k]);
      if (!f) continue;
      const FieldPresentation p = field_presentation(f->name);
      const MapFigure fig = field_map_of(*s, *f, p, ranges[k], o);
      if (o.maps) {
        const fs::path path = out_path(figures_dir, f->name + "_t" + time_tag(s->time), o);
        render_map(path, fig, o.figure);
        written.push_back(path);
      }
      panel.push_back(fig);
    }
    if (o.contacts && (s->particles.size() > 0 || s->contacts.size() > 0)) {
      MapFigure fig;
      fig.title = with_case("Contact forces", o);
      fig.time = s->time;
      fig.x_label = s->x_label;
      fig.y_label = s->y_label;
      fig.particles = &s->particles;
      fig.particle_style.alpha = 1.0;
      if (s->particle_quantity != "-") {
        fig.particle_style.quantity = s->particle_quantity;
        fig.particle_style.unit = s->particle_unit;
      }
      fig.network = &s->contacts;
      fig.network_style.unit = s->force_unit;
      // Zoom on the particles (with a margin), inside the domain: the deposit is a few mm
      // thick in a pipe of several cm (the paper's Figure 4 shows the pile only).
      if (const auto box = particle_window(*s)) {
        fig.x_range = box->first;
        fig.y_range = box->second;
      }
      const fs::path path = out_path(figures_dir, "contacts_t" + time_tag(s->time), o);
      render_map(path, fig, o.figure);
      written.push_back(path);
    }
  }
  if (o.panel && !panel.empty() && panel_columns > 0) {
    FigureOptions po = o.figure;
    po.width_px = o.figure.width_px * static_cast<int>(std::min<std::size_t>(panel_columns, 2));
    po.width_px = std::min(po.width_px, 20000);
    const fs::path path = out_path(figures_dir, "fields_panel", o);
    render_map_panel(path, panel, static_cast<int>(panel_columns), po);
    written.push_back(path);
  }
  return written;
}

std::vector<fs::path> redraw_figures(const fs::path& results_dir, const RunFigureOptions& o) {
  if (!fs::is_directory(results_dir)) {
    throw InputError("results folder does not exist", SourceLocation{results_dir.string(), 0, 0});
  }
  const fs::path series_path = results_dir / "series.csv";
  std::optional<CsvTable> series;
  if (fs::exists(series_path)) series = CsvTable::read(series_path);
  std::vector<Snapshot> snapshots;
  const fs::path data_dir = results_dir / "figures" / "data";
  if (fs::is_directory(data_dir)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(data_dir)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.rfind("snapshot_", 0) == 0 &&
          e.path().extension() == ".txt") {
        files.push_back(e.path());
      }
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) snapshots.push_back(read_snapshot(f));
  }
  if (!series && snapshots.empty()) {
    throw InputError("nothing to plot: no series.csv and no figures/data/snapshot_*.txt",
                     SourceLocation{results_dir.string(), 0, 0});
  }
  return draw_run_figures(results_dir / "figures", snapshots, series ? &*series : nullptr, o);
}

std::vector<fs::path> redraw_figures(const fs::path& results_dir) {
  const RunFigureOptions options;
  return redraw_figures(results_dir, options);
}

}  // namespace frazil::render
