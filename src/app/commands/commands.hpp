#pragma once
// The subcommands of `frazil`, one file each. Every add_*_command() registers its subcommand
// on the CLI11 app; the subcommand's callback does the work and reports failure by throwing
// (InputError: exit 2, RunError: exit 1; see app/cli.hpp).

#include <ostream>

#include <CLI/CLI.hpp>

#include "app/runner_registry.hpp"
#include "render/figure_options.hpp"

namespace frazil::app {

struct CommandContext {
  const RunnerRegistry& runners;
  std::ostream& out;
  std::ostream& err;
};

// frazil run CASE [--out DIR] [--set section.key=value]...
void add_run_command(CLI::App& app, const CommandContext& context);
// frazil check CASE [--set section.key=value]...
void add_check_command(CLI::App& app, const CommandContext& context);
// frazil schema [--markdown]
void add_schema_command(CLI::App& app, const CommandContext& context);

// frazil mesh CASE.toml|MESH.msh [--vtk OUT.vtu]
void add_mesh_command(CLI::App& app, const CommandContext& context);

// frazil plot RESULTS_DIR [--time T]... [--all] [--plane AXIS[=VALUE]] [--format png|svg|pdf]
//             [--width PX] [--dpi DPI]
void add_plot_command(CLI::App& app, const CommandContext& context);

// frazil report RESULTS_DIR [--width PX] [--dpi DPI]: report.html and report.md
void add_report_command(CLI::App& app, const CommandContext& context);

// frazil compare RUN_DIR... [--label L]... [--column C]... [--out DIR] [--log-y]: series.csv
// columns of several runs on common figures.
void add_compare_command(CLI::App& app, const CommandContext& context);

// The runner registered for the case's solver; an InputError at case.solver listing the valid
// solvers if there is none. Shared by run and check.
const RunnerEntry& find_runner(const config::ResolvedConfig& config, const RunnerRegistry& runners);

// Adds the repeatable `--set section.key=value` option.
void add_set_option(CLI::App& command, std::vector<std::string>& overrides);

// Figure settings of the commands that draw (plot, compare): --format, --width, --dpi.
struct FigureArguments {
  std::string format = "png";
  int width = 1200;
  double dpi = 150;
};
void add_figure_options(CLI::App& command, FigureArguments& figure);
render::FigureOptions to_figure_options(const FigureArguments& figure);

}  // namespace frazil::app
