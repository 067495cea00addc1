// frazil plot RESULTS_DIR [--time T]... [--all] [--plane AXIS[=VALUE]] [--format png|svg|pdf]
//                         [--width PX] [--dpi DPI]
//
// Redraws every figure of a finished (or interrupted) run from the run's own files: series.csv,
// the VTK collections fields.pvd, particles.pvd, contacts.pvd and monitors/*.csv
// (render/results_figures.hpp), at the saved snapshots nearest the times asked for; by default
// at the run's output.figure_times (from its resolved case.toml) and its last snapshot, as the
// run drew them.
// A 3D run's maps are cut by a plane: its mid-plane, or the one --plane gives.
#include <memory>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "app/report/resolved_case.hpp"
#include "core/error.hpp"
#include "render/results_figures.hpp"

namespace frazil::app {

namespace {

struct PlotOptions {
  std::string results;
  FigureArguments figure;
  std::vector<double> times;
  bool all = false;
  std::string plane;
};

// "z" (through the mesh centre, set later) or "z=0.01": the plane normal to that axis.
struct PlaneArgument {
  int axis = 2;
  std::optional<double> offset;
};

PlaneArgument parse_plane(const std::string& text) {
  PlaneArgument p;
  const std::string axis = text.substr(0, text.find('='));
  if (axis == "x") {
    p.axis = 0;
  } else if (axis == "y") {
    p.axis = 1;
  } else if (axis == "z") {
    p.axis = 2;
  } else {
    throw InputError(fmt::format("--plane {}: expected x, y or z, optionally =VALUE (m)", text));
  }
  if (const std::size_t eq = text.find('='); eq != std::string::npos) {
    char* end = nullptr;
    const std::string value = text.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0') {
      throw InputError(fmt::format("--plane {}: '{}' is not a number", text, value));
    }
    p.offset = v;
  }
  return p;
}

void plot(const PlotOptions& options, const CommandContext& context) {
  namespace fs = std::filesystem;
  const fs::path results(options.results);
  render::ResultsPlotOptions plot;
  plot.figures.figure = to_figure_options(options.figure);
  plot.all_times = options.all;
  plot.times = options.times;
  if (const auto kase = read_resolved_case(results / "case.toml")) {
    plot.figures.case_name = kase->text("case", "name");
    if (plot.times.empty()) {
      // As the run drew them: at its figure times and at its end.
      plot.times = kase->numbers("output", "figure_times");
      const std::vector<double> saved = render::saved_snapshot_times(results);
      if (!plot.times.empty() && !saved.empty()) plot.times.push_back(saved.back());
    }
  }
  if (!options.plane.empty()) {
    const PlaneArgument p = parse_plane(options.plane);
    plot.plane_axis = p.axis;
    plot.plane_offset = p.offset;
  }
  const render::ResultsPlot drawn = render::plot_results(results, plot);
  for (const auto& file : drawn.files) context.out << file.string() << '\n';
  context.out << fmt::format("{} figures written", drawn.files.size());
  if (!drawn.snapshot_times.empty()) {
    context.out << fmt::format(" (snapshots at t = {:.6g} s{})",
                               fmt::join(drawn.snapshot_times, ", "),
                               drawn.plane ? ", cut " + drawn.plane->description : "");
  }
  context.out << '\n';
}

}  // namespace

void add_plot_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* command = app.add_subcommand(
      "plot", "Redraw every figure of a run from its results folder (VTK and CSV files)");
  command->add_option("results", options->results, "The run's results folder")->required();
  command->add_option("--time", options->times,
                      "Snapshot time in s (the nearest saved one; repeatable; default: the "
                      "run's output.figure_times and its last snapshot)");
  command->add_flag("--all", options->all, "Every saved snapshot");
  command->add_option("--plane", options->plane,
                      "3D runs: the cut plane, normal to x, y or z, through the mesh centre or "
                      "at AXIS=VALUE (m); default: the mid-plane containing the main axis");
  add_figure_options(*command, options->figure);
  command->callback([options, &context] { plot(*options, context); });
}

}  // namespace frazil::app
