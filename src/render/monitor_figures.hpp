#pragma once
// The figures of a monitor's time series (results/monitors/<name>.csv, docs/outputs.md): one
// figure per group of columns drawn together, figures/monitor_<name>.<ext>, or
// monitor_<name>_<k>.<ext> (k = 1, 2, ...) when there are several groups. The run draws them
// from its monitors' own column lists (app/monitors/monitor.hpp); `frazil plot` from the CSV
// alone, with the columns, units and groups that monitor_figure_spec() recognises from the
// column names of each monitor type.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/csv_table.hpp"
#include "render/figure_options.hpp"

namespace frazil::render {

// The size-class columns of the deposit and passage monitors: <prefix>_r<lo>_<hi>um, lo and hi
// the class's radius edges in micrometres (6 significant digits, "{:g}"), e.g. captured_r150_170um.
std::string size_class_column(const std::string& prefix, double lo, double hi);
// The edges (m) of a column named so with this prefix, else nullopt.
std::optional<std::pair<double, double>> parse_size_class_column(const std::string& name,
                                                                 const std::string& prefix);

struct MonitorFigureSpec {
  std::vector<std::string> columns;              // after "time"
  std::vector<std::string> units;                // one per column
  std::vector<std::vector<std::size_t>> groups;  // indices into columns, one figure each
};

// Columns with the same unit drawn together, in order of first appearance.
std::vector<std::vector<std::size_t>> groups_by_unit(const std::vector<std::string>& units);

// The spec of a monitor CSV from its column names (the first, "time", left out): the deposit
// and passage (with their size-class columns, drawn as counts and masses by class), forces,
// pressure_difference, flow_rate, valve, probes, field_stats and error_norm monitors
// of docs/outputs.md; `dim` picks the 2D units (per metre of depth). Columns of no known monitor
// get the unit "" and are drawn together.
MonitorFigureSpec monitor_figure_spec(const std::vector<std::string>& names, int dim);

// Draws the figures of one monitor into `directory`; `steady` labels the x axis "Iteration".
// Groups whose columns hold no finite value are skipped. Returns the files written.
std::vector<std::filesystem::path> draw_monitor_figures(const CsvTable& table,
                                                        const std::string& name,
                                                        const MonitorFigureSpec& spec,
                                                        const std::filesystem::path& directory,
                                                        const FigureOptions& options, bool steady);

}  // namespace frazil::render
