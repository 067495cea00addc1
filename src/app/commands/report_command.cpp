// frazil report RESULTS_DIR [--width PX] [--dpi DPI]
//
// Writes the clogging report of a run into its results folder: report.html, one self-contained
// page (figures inlined), and report.md, its Markdown twin, with the figures in report/
// (app/report/clogging_report.hpp for what it says and where each number comes from).
#include <memory>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "app/report/clogging_report.hpp"
#include "app/report/report_document.hpp"
#include "io/atomic_file.hpp"

namespace frazil::app {

namespace {

struct ReportOptions {
  std::string results;
  FigureArguments figure{"png", 1000, 110};
};

void report(const ReportOptions& options, const CommandContext& context) {
  namespace fs = std::filesystem;
  const fs::path results(options.results);
  const CloggingReport content = gather_clogging_report(results);
  const std::vector<ReportBlock> figures =
      draw_report_figures(content, to_figure_options(options.figure));
  const std::vector<ReportBlock> blocks = report_document(content, figures);
  const std::string title = "Clogging report — " + content.name;
  io::write_file_atomically(results / "report.html", report_html(blocks, title, results));
  io::write_file_atomically(results / "report.md", report_markdown(blocks, title));
  context.out << (results / "report.html").string() << '\n'
              << (results / "report.md").string() << '\n'
              << fmt::format("report written: {} figures\n", figures.size());
}

}  // namespace

void add_report_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Write a run's clogging report (report.html and report.md) into its results folder");
  command->add_option("results", options->results, "The run's results folder")->required();
  command->add_option("--width", options->figure.width, "Figure width in pixels")
      ->check(CLI::Range(200, 10000));
  command->add_option("--dpi", options->figure.dpi, "Figure resolution (dots per inch)")
      ->check(CLI::Range(30.0, 1200.0));
  command->callback([options, &context] { report(*options, context); });
}

}  // namespace frazil::app
