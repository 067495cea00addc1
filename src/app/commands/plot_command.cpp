// frazil plot RESULTS_DIR [--format png|svg|pdf] [--width PX] [--dpi DPI]
//
// Redraws a finished (or interrupted) run's figures from the files in its results folder
// (series.csv and figures/data/snapshot_*.txt; render/run_figures.hpp), so the style, format
// or size can change without re-running.
#include <memory>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "render/run_figures.hpp"

namespace frazil::app {

namespace {

struct PlotOptions {
  std::string results;
  FigureArguments figure;
};

void plot(const PlotOptions& options, const CommandContext& context) {
  render::RunFigureOptions figures;
  figures.figure = to_figure_options(options.figure);
  figures.flow_rate_unit = "m²/s";  // the filter case is 2D: per unit depth
  const auto files = render::redraw_figures(options.results, figures);
  for (const auto& file : files) context.out << file.string() << '\n';
  context.out << fmt::format("{} figures written\n", files.size());
}

}  // namespace

void add_plot_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* command = app.add_subcommand("plot", "Redraw the figures of a run's results folder");
  command->add_option("results", options->results, "The run's results folder")->required();
  add_figure_options(*command, options->figure);
  command->callback([options, &context] { plot(*options, context); });
}

}  // namespace frazil::app
