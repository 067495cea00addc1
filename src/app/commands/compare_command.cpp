// frazil compare RUN_DIR... [--label L]... [--column C]... [--out DIR] [--log-y] [--format F]
//                [--width PX]
//
// Several runs side by side (render/run_comparison.hpp): one figure per series.csv column, each
// run's curve on one frame, e.g. the filter case in consistent and paper mode:
//   frazil compare results/consistent results/paper --label consistent --label paper
// --log-y draws every column on a logarithmic y axis (curves orders of magnitude apart).
#include <memory>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "render/run_comparison.hpp"

namespace frazil::app {

namespace {

struct CompareOptions {
  std::vector<std::string> runs;
  std::vector<std::string> labels;
  std::vector<std::string> columns{"pressure_drop", "captured", "deposit_thickness"};
  std::string out = "comparison";
  bool log_y = false;
  FigureArguments figure;
};

void compare(const CompareOptions& options, const CommandContext& context) {
  const std::vector<std::filesystem::path> folders(options.runs.begin(), options.runs.end());
  const auto runs = render::read_compared_runs(folders, options.labels);
  const auto files = render::draw_run_comparison(options.out, runs, options.columns,
                                                 to_figure_options(options.figure), options.log_y);
  for (const auto& file : files) context.out << file.string() << '\n';
  context.out << fmt::format("{} figures written\n", files.size());
}

}  // namespace

void add_compare_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command =
      app.add_subcommand("compare", "Draw series.csv columns of several runs on common figures");
  command->add_option("runs", options->runs, "Results folders of the runs")->required();
  command->add_option("--label", options->labels, "Legend entry per run (in run order)");
  command->add_option("--column", options->columns,
                      "series.csv columns to draw (default: pressure_drop, captured, "
                      "deposit_thickness)");
  command->add_option("--out", options->out, "Folder for the figures (default: comparison)");
  command->add_flag("--log-y", options->log_y,
                    "Logarithmic y axis on every figure (decade ticks; points <= 0 are left out, "
                    "a column with no positive value is an error)");
  add_figure_options(*command, options->figure);
  command->callback([options, &context] { compare(*options, context); });
}

}  // namespace frazil::app
