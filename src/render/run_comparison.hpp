#pragma once
// Several runs side by side: one figure per series.csv column, the column of every run against
// time on one frame (e.g. the filter case in consistent and paper mode: pressure drop, captured
// particles, deposit thickness). Used by `frazil compare`.
//
// Inputs: RUN/series.csv of each run (docs/architecture.md, "Outputs of a run").
// Outputs: OUT_DIR/compare_<column>.<ext>, one per column asked for.
//
// With log_y every figure has a logarithmic y axis (SeriesPlot::y_log): the filter case's modes
// differ by orders of magnitude in pressure drop, and a linear axis flattens the smaller curve.

#include <filesystem>
#include <string>
#include <vector>

#include "render/csv_table.hpp"
#include "render/figure_options.hpp"
#include "render/series_plot.hpp"

namespace frazil::render {

struct ComparedRun {
  std::string label;  // legend entry, e.g. "consistent mode"
  CsvTable series;    // the run's series.csv
};

// Axis label and unit of a known series.csv column ("pressure_drop" -> "Pressure drop Δp", "Pa");
// other columns get their own name and no unit.
struct ColumnPresentation {
  std::string label;
  std::string unit;
};
ColumnPresentation column_presentation(const std::string& column);

// The plot of `column` against time for every run, in run order (palette colours, solid lines).
// InputError naming the run and the columns it has if a run lacks `column` or "time"; with log_y,
// InputError naming the run and the column if the column has no positive value in that run.
SeriesPlot comparison_plot(const std::vector<ComparedRun>& runs, const std::string& column,
                           bool log_y = false);

// Reads RUN/series.csv of each folder; labels default to the folder names.
std::vector<ComparedRun> read_compared_runs(const std::vector<std::filesystem::path>& folders,
                                            const std::vector<std::string>& labels);

// Writes one figure per column into out_dir (every column checked first); returns the files
// written.
std::vector<std::filesystem::path> draw_run_comparison(const std::filesystem::path& out_dir,
                                                       const std::vector<ComparedRun>& runs,
                                                       const std::vector<std::string>& columns,
                                                       const FigureOptions& options,
                                                       bool log_y = false);

}  // namespace frazil::render
