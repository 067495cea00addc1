// Figures of a results folder from its VTK and CSV files (see results_figures.hpp).

#include "render/results_figures.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtk_reader.hpp"
#include "render/monitor_figures.hpp"
#include "render/vtk_snapshot.hpp"

namespace frazil::render {

namespace fs = std::filesystem;

namespace {

std::vector<io::PvdEntry> entries_of(const fs::path& pvd) {
  return fs::exists(pvd) ? io::read_pvd(pvd) : std::vector<io::PvdEntry>{};
}

// The entries nearest each wanted time, each once, in time order.
std::vector<io::PvdEntry> chosen(const std::vector<io::PvdEntry>& entries,
                                 const ResultsPlotOptions& o) {
  if (entries.empty()) return {};
  if (o.all_times) return entries;
  if (o.times.empty()) return {entries.back()};
  std::vector<io::PvdEntry> out;
  for (const double t : o.times) {
    const io::PvdEntry e = *io::nearest_entry(entries, t);
    const bool seen = std::any_of(out.begin(), out.end(),
                                  [&](const io::PvdEntry& x) { return x.file == e.file; });
    if (!seen) out.push_back(e);
  }
  std::sort(out.begin(), out.end(),
            [](const io::PvdEntry& a, const io::PvdEntry& b) { return a.time < b.time; });
  return out;
}

// The entry of another collection written with `e` (same time, else the nearest).
std::optional<io::PvdEntry> partner(const std::vector<io::PvdEntry>& entries,
                                    const io::PvdEntry& e) {
  return io::nearest_entry(entries, e.time);
}

// The plane asked for, through the grid's centre (mid_plane()'s origin) unless an offset is given.
CutPlane cut_plane_of(const io::VtkDataSet& grid, const ResultsPlotOptions& o) {
  const CutPlane mid = mid_plane(grid);
  if (!o.plane_axis && !o.plane_offset) return mid;
  // The index of a coordinate axis given as a unit vector.
  const auto axis_of = [](const Vec3& e) {
    int k = 0;
    e.cwiseAbs().maxCoeff(&k);
    return k;
  };
  const int axis = o.plane_axis ? *o.plane_axis : axis_of(mid.normal);
  Vec3 origin = mid.origin;
  if (o.plane_offset) origin[axis] = *o.plane_offset;
  // The horizontal axis: the mid-plane's own (the main axis) when it lies in the new plane.
  const int main_axis = axis_of(mid.u);
  return CutPlane::normal_to_axis(axis, origin, main_axis != axis ? main_axis : -1);
}

}  // namespace

std::vector<double> saved_snapshot_times(const fs::path& results) {
  std::vector<io::PvdEntry> e = entries_of(results / "fields.pvd");
  if (e.empty()) e = entries_of(results / "particles.pvd");
  std::vector<double> t;
  for (const io::PvdEntry& x : e) t.push_back(x.time);
  return t;
}

ResultsPlot plot_results(const fs::path& results, const ResultsPlotOptions& options) {
  if (!fs::is_directory(results)) {
    throw InputError("results folder does not exist", SourceLocation{results.string(), 0, 0});
  }
  options.figures.figure.validate();
  const fs::path figures_dir = options.out_dir.empty() ? results / "figures" : options.out_dir;
  const std::vector<io::PvdEntry> fields = entries_of(results / "fields.pvd");
  const std::vector<io::PvdEntry> particles = entries_of(results / "particles.pvd");
  const std::vector<io::PvdEntry> contacts = entries_of(results / "contacts.pvd");
  const bool has_series = fs::exists(results / "series.csv");
  std::vector<fs::path> monitor_files;
  if (fs::is_directory(results / "monitors")) {
    for (const auto& e : fs::directory_iterator(results / "monitors")) {
      if (e.is_regular_file() && e.path().extension() == ".csv") monitor_files.push_back(e.path());
    }
    std::sort(monitor_files.begin(), monitor_files.end());
  }
  if (!has_series && fields.empty() && particles.empty() && monitor_files.empty()) {
    throw InputError("nothing to plot: no series.csv, fields.pvd, particles.pvd or monitors/*.csv",
                     SourceLocation{results.string(), 0, 0});
  }

  ResultsPlot out;
  RunFigureOptions o = options.figures;
  std::vector<Snapshot> snapshots;
  const std::vector<io::PvdEntry> wanted = chosen(fields.empty() ? particles : fields, options);
  for (const io::PvdEntry& e : wanted) {
    std::optional<io::VtkDataSet> grid, cloud, network;
    if (!fields.empty()) grid = io::read_vtk_xml(e.file);
    if (const auto p = partner(particles, e)) cloud = io::read_vtk_xml(p->file);
    if (const auto c = partner(contacts, e)) network = io::read_vtk_xml(c->file);
    if (grid && is_3d_grid(*grid)) out.three_d = true;
    VtkSnapshotSources src;
    src.time = e.time;
    src.fields = grid ? &*grid : nullptr;
    src.particles = cloud ? &*cloud : nullptr;
    src.contacts = network ? &*network : nullptr;
    std::optional<CutPlane> plane;
    if (grid && out.three_d) plane = cut_plane_of(*grid, options);
    if (!plane && !grid && cloud) {
      // Particles only: 3D if any centre leaves z = 0.
      const bool off_plane = std::any_of(cloud->points.begin(), cloud->points.end(),
                                         [](const Vec3& x) { return x.z() != 0.0; });
      if (off_plane) {
        out.three_d = true;
        plane = CutPlane::normal_to_axis(2, Vec3::Zero());
      }
    }
    snapshots.push_back(snapshot_from_vtk(src, out.three_d ? plane : std::nullopt));
    if (out.three_d && plane) out.plane = plane;
    out.snapshot_times.push_back(e.time);
  }
  if (out.plane) {
    const std::string cut = "cut " + out.plane->description;
    o.case_name = o.case_name.empty() ? cut : o.case_name + ", " + cut;
  }
  const bool has_alpha = std::any_of(snapshots.begin(), snapshots.end(), [](const Snapshot& s) {
    return s.find_field("solid_fraction") != nullptr;
  });
  o.fields = has_alpha ? std::vector<std::string>{"solid_fraction", "velocity_magnitude"}
                       : std::vector<std::string>{"velocity_magnitude", "pressure"};
  out.fields = o.fields;
  o.particles_on_maps = out.three_d;
  o.flow_rate_unit = out.three_d ? "m³/s" : "m²/s";
  std::optional<CsvTable> series;
  if (has_series) series = CsvTable::read(results / "series.csv");
  // A steady fluid run's series is by iteration: no time series figures of its own.
  const bool timed = series && series->has("time");
  out.files = draw_run_figures(figures_dir, snapshots, timed ? &*series : nullptr, o);

  if (options.deposit_maps) {
    const std::optional<double> at =
        out.snapshot_times.empty() ? std::nullopt : std::optional(out.snapshot_times.back());
    out.deposit_maps =
        draw_deposit_maps(results, figures_dir, o.figure, options.figures.case_name, at);
    for (const DepositMap& d : out.deposit_maps) out.files.push_back(d.figure);
  }

  const int dim = out.three_d || snapshots.empty() ? 3 : 2;
  const bool steady = series && !series->names().empty() && series->names().front() == "iteration";
  for (const fs::path& f : options.monitors ? monitor_files : std::vector<fs::path>{}) {
    const CsvTable table = CsvTable::read(f);
    if (table.names().empty() || table.names().front() != "time") continue;
    const std::vector<std::string> names(table.names().begin() + 1, table.names().end());
    const auto drawn = draw_monitor_figures(
        table, f.stem().string(), monitor_figure_spec(names, dim), figures_dir, o.figure, steady);
    out.files.insert(out.files.end(), drawn.begin(), drawn.end());
  }
  return out;
}

}  // namespace frazil::render
