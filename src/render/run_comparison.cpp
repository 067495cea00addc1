#include "render/run_comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace frazil::render {

namespace fs = std::filesystem;

ColumnPresentation column_presentation(const std::string& column) {
  struct Known {
    const char* column;
    const char* label;
    const char* unit;
  };
  static const Known kKnown[] = {
      {"pressure_drop", "Pressure drop Δp", "Pa"},
      {"pressure_drop_filter_faces", "Pressure drop across the filter", "Pa"},
      {"flow_rate", "Flow rate Q", "m²/s"},  // series.csv of a 2D run: per unit depth
      {"injected", "Particles injected", ""},
      {"in_domain", "Particles in the domain", ""},
      {"captured", "Particles captured", ""},
      {"escaped", "Particles escaped", ""},
      {"bed_height", "Bed height", "m"},
      {"deposit_thickness", "Deposit thickness", "m"},
      {"deposit_mean_alpha", "Mean solid fraction of the deposit", ""},
      {"filter_force", "Force on the filter", "N/m"},
      {"deposit_drag", "Drag on the deposit", "N/m"},
      {"max_alpha", "Largest solid fraction", ""},
  };
  for (const Known& k : kKnown) {
    if (column == k.column) return {k.label, k.unit};
  }
  return {column, ""};
}

SeriesPlot comparison_plot(const std::vector<ComparedRun>& runs, const std::string& column,
                           bool log_y) {
  if (runs.empty()) throw InputError("nothing to compare: no runs given");
  const ColumnPresentation shown = column_presentation(column);
  SeriesPlot plot;
  plot.title = shown.label;
  plot.y_label = shown.label;
  plot.y_unit = shown.unit;
  plot.y_log = log_y;
  for (const ComparedRun& run : runs) {
    for (const char* needed : {"time", column.c_str()}) {
      if (!run.series.has(needed)) {
        throw InputError(fmt::format("run '{}' has no column '{}' in its series.csv (it has: {})",
                                     run.label, needed, fmt::join(run.series.names(), ", ")));
      }
    }
    plot.series.push_back(series_from_table(run.series, "time", column, run.label));
    const std::vector<double>& y = plot.series.back().y;
    if (log_y &&
        std::none_of(y.begin(), y.end(), [](double v) { return v > 0.0 && std::isfinite(v); })) {
      throw InputError(fmt::format(
          "run '{}': column '{}' has no positive value, so it cannot be drawn with a logarithmic "
          "y axis (--log-y)",
          run.label, column));
    }
  }
  return plot;
}

std::vector<ComparedRun> read_compared_runs(const std::vector<fs::path>& folders,
                                            const std::vector<std::string>& labels) {
  if (!labels.empty() && labels.size() != folders.size()) {
    throw InputError(fmt::format("{} labels for {} runs: give one label per run, or none",
                                 labels.size(), folders.size()));
  }
  std::vector<ComparedRun> runs;
  for (std::size_t k = 0; k < folders.size(); ++k) {
    fs::path name = folders[k].lexically_normal();
    if (name.filename().empty()) name = name.parent_path();  // "results/run/" -> "run"
    const std::string label = labels.empty() ? name.filename().string() : labels[k];
    runs.push_back({label, CsvTable::read(folders[k] / "series.csv")});
  }
  return runs;
}

std::vector<fs::path> draw_run_comparison(const fs::path& out_dir,
                                          const std::vector<ComparedRun>& runs,
                                          const std::vector<std::string>& columns,
                                          const FigureOptions& options, bool log_y) {
  options.validate();
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw RunError("cannot create " + out_dir.string() + ": " + ec.message());
  std::vector<SeriesPlot> plots;  // every column checked before any figure is written
  for (const std::string& column : columns) plots.push_back(comparison_plot(runs, column, log_y));
  std::vector<fs::path> written;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const fs::path path = out_dir / ("compare_" + columns[k] + "." + extension(options.format));
    render_series_plot(path, plots[k], options);
    written.push_back(path);
  }
  return written;
}

}  // namespace frazil::render
