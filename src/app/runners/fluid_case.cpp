#include "app/runners/fluid_case.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/series_writer.hpp"
#include "io/pvd_collection.hpp"
#include "io/vtk_unstructured.hpp"
#include "render/figure_data.hpp"
#include "render/run_figures.hpp"

namespace frazil::app {

namespace fs = std::filesystem;

fluid::FluidParams read_fluid_params(const config::ResolvedConfig& cfg) {
  fluid::FluidParams p;
  apply_fluid_keys(cfg, p);
  return p;
}

void apply_fluid_keys(const config::ResolvedConfig& cfg, fluid::FluidParams& p) {
  p.density = cfg.get_real("fluid.density");
  p.viscosity = cfg.get_real("fluid.viscosity");
  p.algorithm = cfg.get_string("fluid.algorithm");
  p.time_scheme = cfg.get_string("fluid.time_scheme");
  p.order = static_cast<int>(cfg.get_int("fluid.order"));
  p.max_outer_iterations = static_cast<int>(cfg.get_int("fluid.max_outer_iterations"));
  p.max_steady_iterations = static_cast<int>(cfg.get_int("fluid.max_steady_iterations"));
  p.outer_tolerance = cfg.get_real("fluid.outer_tolerance");
  p.relax_velocity = cfg.get_real("fluid.relax_velocity");
  p.relax_pressure = cfg.get_real("fluid.relax_pressure");
  p.non_orthogonal_correctors = static_cast<int>(cfg.get_int("fluid.non_orthogonal_correctors"));
}

namespace {

long step_count(const TimeSettings& time) {
  if (time.steps) return static_cast<long>(*time.steps);
  return std::max(1L, std::lround(*time.end_time / time.dt));
}

const std::vector<std::string> kSteadyColumns{
    "iteration", "residual_u", "residual_v", "residual_w", "residual_continuity", "mass_imbalance"};
const std::vector<std::string> kTransientColumns{
    "time",       "pressure_drop", "flow_rate",           "outer_iterations", "residual_u",
    "residual_v", "residual_w",    "residual_continuity", "mass_imbalance"};

void write_residuals(SeriesWriter& series, std::size_t first, const fluid::IterationReport& it) {
  for (std::size_t d = 0; d < 3; ++d) series.set(first + d, it.momentum_residual[d]);
  series.set(first + 3, it.continuity);
  series.set(first + 4, it.mass_imbalance);
}

struct Errors {
  std::vector<Vec3> du;
  std::vector<Real> dp;
  FluidCaseErrors norms;
};

Errors errors_of(const FluidCaseSetup& s, const fluid::FluidSolver& f) {
  const mesh::Mesh& m = s.mesh;
  const auto n = static_cast<std::size_t>(m.n_cells());
  Errors e;
  e.du.resize(n);
  e.dp.assign(n, 0.0);
  Real vol = 0, su = 0, sref = 0, mean_p = 0, mean_exact = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    const Vec3 exact = (*s.exact_velocity)(x);
    e.du[c] = f.velocity().at(c) - exact;
    const Real v = m.cell_volume(c);
    vol += v;
    su += v * e.du[c].squaredNorm();
    sref += v * exact.squaredNorm();
    if (s.exact_pressure) {
      mean_p += v * f.pressure()[c];
      mean_exact += v * (*s.exact_pressure)(x);
    }
  }
  e.norms.velocity_l2 = std::sqrt(su / vol);
  e.norms.velocity_l2_relative = sref > 0 ? std::sqrt(su / sref) : 0.0;
  if (s.exact_pressure) {
    const Real shift = s.pressure_up_to_constant ? (mean_p - mean_exact) / vol : 0.0;
    Real sp = 0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      e.dp[c] = f.pressure()[c] - shift - (*s.exact_pressure)(m.cell_centroid(c));
      sp += m.cell_volume(c) * e.dp[c] * e.dp[c];
    }
    e.norms.pressure_l2 = std::sqrt(sp / vol);
  }
  return e;
}

class FluidOutput {
 public:
  FluidOutput(const fs::path& results, const FluidCaseSetup& setup)
      : results_(results), setup_(setup), fields_(results / "fields.pvd") {
    fs::create_directories(results / "fields");
  }
  void write_vtk(const fluid::FluidSolver& f, Real time) {
    // io fields are spans: every array lives until the file is written.
    const auto n = static_cast<std::size_t>(setup_.mesh.n_cells());
    std::vector<Vec3> u(n);
    for (Index c = 0; c < setup_.mesh.n_cells(); ++c) u[c] = f.velocity().at(c);
    io::FieldSet cells;
    cells.vectors.push_back({"velocity", u});
    cells.scalars.push_back({"pressure", f.pressure()});
    Errors e;
    if (setup_.exact_velocity) {
      e = errors_of(setup_, f);
      cells.vectors.push_back({"velocity_error", e.du});
      if (setup_.exact_pressure) cells.scalars.push_back({"pressure_error", e.dp});
    }
    const fs::path file = fs::path("fields") / fmt::format("fields_{:05d}.vtu", count_++);
    io::write_vtu(results_ / file, setup_.mesh, cells);
    fields_.add(time, file);
  }

 private:
  fs::path results_;
  const FluidCaseSetup& setup_;
  io::PvdCollection fields_;
  int count_ = 0;
};

// Velocity magnitude and pressure maps of a 2D state (figure data first, then the figures).
void draw_figures(const RunContext& context, const FluidCaseSetup& s, const fluid::FluidSolver& f,
                  Real time) {
  const mesh::Mesh& m = s.mesh;
  if (m.dim() != 2) {
    spdlog::info("figures: none for a 3D mesh (open fields.pvd in ParaView)");
    return;
  }
  render::Snapshot snap;
  snap.time = time;
  std::vector<std::array<double, 2>> corners;
  render::CellField speed{"velocity_magnitude", "m/s", {}}, pressure{"pressure", "Pa", {}};
  for (Index c = 0; c < m.n_cells(); ++c) {
    corners.clear();
    for (Index p : m.cell_points(c)) corners.push_back({m.points()[p].x(), m.points()[p].y()});
    snap.mesh.add_polygon(corners);
    speed.values.push_back(f.velocity().at(c).norm());
    pressure.values.push_back(f.pressure()[c]);
  }
  snap.fields = {speed, pressure};
  const fs::path figures = context.results / "figures";
  fs::create_directories(figures / "data");
  render::write_snapshot(figures / "data" / render::snapshot_file_name(time), snap);
  const RunSettings& run = context.settings;
  render::RunFigureOptions options;
  options.figure.format = render::image_format_from_name(run.output.figure_format);
  options.figure.width_px = run.output.figure_width_px;
  options.figure.dpi = run.output.figure_dpi;
  options.case_name = run.case_info.name;
  options.fields = {"velocity_magnitude", "pressure"};
  options.series = false;
  options.contacts = false;
  options.panel = false;
  const auto files = render::draw_run_figures(figures, {snap}, nullptr, options);
  spdlog::info("figures: {} files in {}", files.size(), figures.string());
}

}  // namespace

std::optional<FluidCaseErrors> run_fluid_case(RunContext& context, FluidCaseSetup setup) {
  const RunSettings& run = context.settings;
  const bool steady = context.config.get_bool("fluid.steady");
  spdlog::info(
      "{}: {} cells ({}D), {}, MLS degree {}", setup.kind, setup.mesh.n_cells(), setup.mesh.dim(),
      steady ? (setup.params.algorithm == "simplec" ? "steady SIMPLEC" : "steady SIMPLE")
             : fmt::format("transient {} {}", setup.params.algorithm, setup.params.time_scheme),
      setup.params.order);
  fluid::FluidSolver f(setup.mesh, setup.params, setup.boundary(setup.mesh));
  if (setup.initial_velocity)
    f.set_initial_condition(*setup.initial_velocity, [](const Vec3&) { return 0.0; });
  FluidOutput output(context.results, setup);
  Real time = 0;
  if (steady) {
    SeriesWriter series(context.results / "series.csv", kSteadyColumns);
    fluid::StepReport r;
    {
      auto t = context.timers.scope("steady solve");
      r = f.solve_steady();
    }
    for (std::size_t k = 0; k < r.iterations.size(); ++k) {
      series.set(std::size_t{0}, static_cast<double>(k + 1));
      write_residuals(series, 1, r.iterations[k]);
      series.end_row();
    }
    spdlog::info("steady solve: {} iterations, {}converged (final residual {:.3g})",
                 r.outer_iterations, r.converged ? "" : "NOT ",
                 r.iterations.empty() ? 0.0 : r.last().max_residual(setup.mesh.dim()));
    if (run.output.vtk) output.write_vtk(f, 0.0);
    if (!r.converged)
      throw RunError(fmt::format(
          "{}: steady solve not converged to fluid.outer_tolerance = {} in {} iterations "
          "(raise fluid.max_steady_iterations or lower the relaxation factors)",
          setup.kind, setup.params.outer_tolerance, r.outer_iterations));
  } else {
    SeriesWriter series(context.results / "series.csv", kTransientColumns);
    const long steps = step_count(run.time);
    ProgressBar progress;
    for (long n = 1; n <= steps; ++n) {
      fluid::StepReport r;
      {
        auto t = context.timers.scope("fluid step");
        r = f.step(run.time.dt);
      }
      time = r.time;
      series.set(std::size_t{0}, time);
      if (!setup.inlet.empty()) {
        series.set(std::size_t{1}, f.pressure_drop(setup.inlet, setup.outlet));
        series.set(std::size_t{2}, f.flow_rate(setup.outlet));
      }
      series.set(std::size_t{3}, r.outer_iterations);
      write_residuals(series, 4, r.last());
      series.end_row();
      if (run.output.vtk && (n % run.output.every_steps == 0 || n == steps)) {
        auto t = context.timers.scope("output");
        output.write_vtk(f, time);
      }
      progress.update(n, static_cast<double>(n) / static_cast<double>(steps));
    }
    progress.finish();
  }
  if (!setup.inlet.empty())
    spdlog::info("pressure drop {} -> {}: {:.6g} Pa, flow rate {:.6g} m^{}/s", setup.inlet,
                 setup.outlet, f.pressure_drop(setup.inlet, setup.outlet),
                 f.flow_rate(setup.outlet), setup.mesh.dim());
  if (run.output.figures) {
    auto t = context.timers.scope("figures");
    draw_figures(context, setup, f, time);
  }
  if (setup.reference_report) spdlog::info("{}", setup.reference_report(f));
  if (!setup.exact_velocity) return std::nullopt;
  const FluidCaseErrors e = errors_of(setup, f).norms;
  spdlog::info("error against the exact solution: velocity L2 {:.4g} m/s ({:.4g} relative){}",
               e.velocity_l2, e.velocity_l2_relative,
               setup.exact_pressure ? fmt::format(", pressure L2 {:.4g} Pa", e.pressure_l2) : "");
  return e;
}

}  // namespace frazil::app
