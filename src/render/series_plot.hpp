#pragma once
// Time-series plots: several series y(x) on one frame, optionally some on a second y axis
// (e.g. pressure drop on the left, flow rate on the right), with 1-2-5 ticks, a light grid,
// axis labels with units, a title and a legend. A NaN in a series breaks its line.
//
// Ranges: x defaults to the data range (time from start to end), y to the data range, widened
// to at least 1 % of its largest magnitude about its middle (a flat series stays flat instead of
// showing its round-off; axes.hpp, with_minimum_relative_span) and then to the enclosing nice
// ticks; either can be fixed.
//
// Logarithmic left y axis (y_log): for series that differ by orders of magnitude. Decade ticks
// with 2..9 x 10^k minor ticks and grid (log_axis.hpp); the default range is the positive data
// range widened to whole decades. A point with y <= 0 has no place on it and breaks the line like
// a NaN; a left-axis series without a single positive finite y is an InputError naming it.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/axes.hpp"
#include "render/csv_table.hpp"
#include "render/figure_options.hpp"
#include "render/legend.hpp"

namespace frazil::render {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  int axis = 0;               // 0 = left y axis, 1 = right y axis
  std::optional<Rgb> colour;  // default: the palette colour of its position
  bool dashed = false;
};

struct SeriesPlot {
  std::string title;
  std::string x_label = "Time";
  std::string x_unit = "s";
  std::string y_label;
  std::string y_unit;
  std::string y2_label;  // second axis, used if a series has axis = 1
  std::string y2_unit;
  std::optional<Range> x_range;
  std::optional<Range> y_range;  // with y_log: 0 < lo < hi
  std::optional<Range> y2_range;
  bool y_log = false;  // logarithmic left y axis (the right one stays linear)
  bool grid = true;
  std::optional<Corner> legend_corner;  // default: the corner hiding the fewest data points
  std::vector<Series> series;
};

struct SeriesLayout {
  Axes axes;                  // x and left y
  std::optional<Axes> axes2;  // x and right y
};

// Series (x_column, y_column) of a table; InputError naming the missing column.
Series series_from_table(const CsvTable& table, std::string_view x_column,
                         std::string_view y_column, std::string label, int axis = 0);

// Draws into `cell`; InputError for an empty plot, series with x/y of different sizes, or (y_log)
// a left-axis series with no positive finite y or a y_range that is not positive.
SeriesLayout draw_series_plot(Canvas& canvas, const PixelRect& cell, const SeriesPlot& plot);
// Writes the plot; options.height_px = 0 gives 0.6 * width_px.
SeriesLayout render_series_plot(const std::filesystem::path& path, const SeriesPlot& plot,
                                const FigureOptions& options);

}  // namespace frazil::render
