// Figures of the deposit thickness maps (see deposit_map_figures.hpp).

#include "render/deposit_map_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "core/error.hpp"
#include "io/pvd_reader.hpp"
#include "render/map_figure.hpp"
#include "render/series_plot.hpp"

namespace frazil::render {

namespace fs = std::filesystem;

namespace {

const io::VtkArray& cell_array(const io::VtkDataSet& map, const char* name,
                               const std::string& source) {
  const io::VtkArray* a = map.find_cell_array(name);
  if (a == nullptr || a->n_tuples() != map.n_cells()) {
    throw InputError(fmt::format("deposit map: no '{}' cell array with one value per face", name),
                     SourceLocation{source, 0, 0});
  }
  return *a;
}

// The cells of the map: polygons (3D) or segments (2D), as point lists.
std::vector<std::vector<std::int64_t>> cells_of(const io::VtkDataSet& map) {
  const io::VtkCells& cells = map.polys.size() > 0 ? map.polys : map.lines;
  std::vector<std::vector<std::int64_t>> out;
  for (std::size_t c = 0; c < cells.size(); ++c) out.push_back(cells.points_of(c));
  return out;
}

const char* kAxis[] = {"x", "y", "z"};

void draw_profile(const DepositMap& d, const io::VtkDataSet& map, const std::vector<double>& h,
                  const std::string& title, const FigureOptions& options) {
  // The axis along which the zone spreads most.
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  for (const Vec3& x : map.points) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const int axis = (hi - lo).x() >= (hi - lo).y() ? 0 : 1;
  struct Step {
    double a, b, h;
  };
  std::vector<Step> steps;
  const auto cells = cells_of(map);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    double a = INFINITY, b = -INFINITY;
    for (const std::int64_t p : cells[c]) {
      a = std::min(a, map.points[p][axis]);
      b = std::max(b, map.points[p][axis]);
    }
    steps.push_back({a, b, 1e3 * h[c]});
  }
  std::sort(steps.begin(), steps.end(), [](const Step& x, const Step& y) { return x.a < y.a; });
  Series s;
  s.label = "deposit thickness";
  for (const Step& k : steps) {
    s.x.insert(s.x.end(), {k.a, k.b});
    s.y.insert(s.y.end(), {k.h, k.h});
  }
  SeriesPlot plot;
  plot.title = title;
  plot.x_label = fmt::format("Position along the zone, {}", kAxis[axis]);
  // Swapped in rather than assigned: GCC 12 warns (-Wrestrict) on assigning these literals.
  std::string m = "m", thickness = "Deposit thickness", mm = "mm";
  plot.x_unit.swap(m);
  plot.y_label.swap(thickness);
  plot.y_unit.swap(mm);
  plot.y_range = Range{0.0, d.max > 0 ? 1.05e3 * d.max : 1.0};  // from 0: the bare filter
  plot.series.push_back(std::move(s));
  render_series_plot(d.figure, plot, options);
}

void draw_face_map(const DepositMap& d, const io::VtkDataSet& map, const std::vector<double>& h,
                   const io::VtkArray& area, const std::string& title,
                   const FigureOptions& options) {
  // The plane of the view: normal to the zone's mean normal.
  Vec3 n = Vec3::Zero();
  const io::VtkArray* normal = map.find_cell_array("normal");
  if (normal != nullptr && normal->components == 3 && normal->n_tuples() == map.n_cells()) {
    for (std::size_t c = 0; c < map.n_cells(); ++c)
      n += area.values[c] *
           Vec3(normal->values[3 * c], normal->values[3 * c + 1], normal->values[3 * c + 2]);
  }
  const auto cells = cells_of(map);
  if (!(n.norm() > 0)) {  // from the polygons' own orientation
    for (const auto& cell : cells)
      for (std::size_t k = 1; k + 1 < cell.size(); ++k)
        n += (map.points[cell[k]] - map.points[cell[0]])
                 .cross(map.points[cell[k + 1]] - map.points[cell[0]]);
  }
  n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3(1, 0, 0);
  int a = 0;
  n.cwiseAbs().maxCoeff(&a);
  Vec3 u, v;
  std::string u_label = "u", v_label = "v";
  if (std::abs(std::abs(n[a]) - 1.0) < 1e-9) {
    const int i = a == 0 ? 1 : 0, j = a == 2 ? 1 : 2;
    u = Vec3::Unit(i);
    v = Vec3::Unit(j);
    u_label = kAxis[i];
    v_label = kAxis[j];
  } else {
    int least = 0;
    n.cwiseAbs().minCoeff(&least);
    u = (Vec3::Unit(least) - n[least] * n).normalized();
    v = n.cross(u);
    u_label = fmt::format("u = ({:.3g}, {:.3g}, {:.3g})", u.x(), u.y(), u.z());
    v_label = fmt::format("v = ({:.3g}, {:.3g}, {:.3g})", v.x(), v.y(), v.z());
  }
  Polygons2D polygons;
  std::vector<double> mm;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::vector<std::array<double, 2>> corners;
    for (const std::int64_t p : cells[c])
      corners.push_back({map.points[p].dot(u), map.points[p].dot(v)});
    polygons.add_polygon(corners);
    mm.push_back(1e3 * h[c]);
  }
  MapFigure f;
  f.title = title;
  f.time = d.time;
  f.x_label = u_label;
  f.y_label = v_label;
  f.mesh = &polygons;
  f.values = mm;
  f.field.quantity = "Deposit thickness";
  f.field.unit = "mm";
  f.field.vmin = 0.0;
  f.field.vmax = d.max > 0 ? 1e3 * d.max : 1.0;
  f.field.show_edges = cells.size() <= 2000;
  render_map(d.figure, f, options);
}

}  // namespace

std::vector<fs::path> deposit_map_collections(const fs::path& results) {
  std::vector<fs::path> out;
  if (!fs::is_directory(results)) return out;
  for (const auto& e : fs::directory_iterator(results)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.starts_with("deposit_") && e.path().extension() == ".pvd")
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

double deposit_map_mean(const io::VtkDataSet& map, const std::string& source) {
  const io::VtkArray& h = cell_array(map, "deposit_thickness", source);
  const io::VtkArray& a = cell_array(map, "area", source);
  double ha = 0, total = 0;
  for (std::size_t c = 0; c < h.values.size(); ++c) {
    ha += h.values[c] * a.values[c];
    total += a.values[c];
  }
  return total > 0 ? ha / total : 0.0;
}

std::vector<DepositMap> draw_deposit_maps(const fs::path& results, const fs::path& directory,
                                          const FigureOptions& options,
                                          const std::string& case_name,
                                          std::optional<double> time) {
  std::vector<DepositMap> out;
  for (const fs::path& pvd : deposit_map_collections(results)) {
    const std::vector<io::PvdEntry> entries = io::read_pvd(pvd);
    if (entries.empty()) continue;
    const io::PvdEntry e = time ? *io::nearest_entry(entries, *time) : entries.back();
    const io::VtkDataSet map = io::read_vtk_xml(e.file);
    DepositMap d;
    d.name = pvd.stem().string().substr(std::string("deposit_").size());
    d.pvd = pvd;
    d.time = e.time;
    d.file = e.file;
    const io::VtkArray& h = cell_array(map, "deposit_thickness", e.file.string());
    const io::VtkArray& area = cell_array(map, "area", e.file.string());
    d.mean = deposit_map_mean(map, e.file.string());
    for (const double x : h.values) d.max = std::max(d.max, x);
    fs::create_directories(directory);
    d.figure = directory / fmt::format("deposit_{}.{}", d.name, extension(options.format));
    const std::string title = fmt::format(
        "Deposit thickness on {} (mean {:.3g} mm, max {:.3g} mm){}", d.name, 1e3 * d.mean,
        1e3 * d.max, case_name.empty() ? std::string() : " — " + case_name);
    const bool planar = map.polys.size() == 0;
    if (planar) {
      draw_profile(d, map, h.values, fmt::format("{} at t = {:.4g} s", title, d.time), options);
    } else {
      draw_face_map(d, map, h.values, area, title, options);
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace frazil::render
