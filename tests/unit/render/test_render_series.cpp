// Time-series plots read back from their PNG: a known line is drawn where the axes say; and
// the CSV reader reads columns by name and reports malformed input with line and column.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "png_probe.hpp"
#include "render/series_plot.hpp"

namespace frazil::render {
namespace {

using testing::line_row;
using testing::PngProbe;

TEST(SeriesPlot, KnownLineIsWhereTheAxesSay) {
  SeriesPlot plot;
  plot.title = "Pressure drop";
  plot.y_label = "Δp";
  plot.y_unit = "Pa";
  plot.grid = false;  // grid lines would blend with the line
  Series s;
  s.label = "Δp = 2 + 3 t";
  for (int i = 0; i <= 50; ++i) {
    s.x.push_back(0.06 * i);
    s.y.push_back(2.0 + 3.0 * 0.06 * i);
  }
  s.colour = rgb8(31, 119, 180);
  plot.series.push_back(s);
  plot.legend_corner = Corner::bottom_right;
  const auto path = testing::output_dir() / "known_line.png";
  FigureOptions o;
  o.width_px = 800;
  const SeriesLayout layout = render_series_plot(path, plot, o);
  PngProbe png(path);
  const Axes& ax = layout.axes;
  // The axes cover the data: x exactly, y widened to nice ticks around [2, 11].
  EXPECT_DOUBLE_EQ(ax.x_range().lo, 0.0);
  EXPECT_DOUBLE_EQ(ax.x_range().hi, 3.0);
  EXPECT_LE(ax.y_range().lo, 2.0);
  EXPECT_GE(ax.y_range().hi, 11.0);
  for (double t : {0.7, 2.1}) {
    const int x = static_cast<int>(ax.px(t));
    const double row = line_row(png, x, *s.colour, static_cast<int>(ax.frame().y) + 2,
                                static_cast<int>(ax.frame().bottom()) - 2);
    ASSERT_GT(row, 0.0) << "no line found at t = " << t;
    const double t_px = ax.data_x(x + 0.5);
    const double y_data = ax.data_y(row);
    // Within one pixel of the line in data units.
    EXPECT_NEAR(y_data, 2.0 + 3.0 * t_px, 1.0 / ax.scale_y()) << "t = " << t;
  }
}

TEST(SeriesPlot, TwinAxesPutEachSeriesOnItsOwnScale) {
  SeriesPlot plot;
  plot.title = "Two scales";
  plot.grid = false;
  Series a;
  a.label = "left";
  Series b;
  b.label = "right";
  b.axis = 1;
  for (int i = 0; i <= 20; ++i) {
    a.x.push_back(i);
    a.y.push_back(1000.0);
    b.x.push_back(i);
    b.y.push_back(1e-3 * i);
  }
  a.colour = rgb8(214, 39, 40);
  b.colour = rgb8(31, 119, 180);
  plot.series = {a, b};
  const auto path = testing::output_dir() / "twin_axes.png";
  const SeriesLayout layout = render_series_plot(path, plot, {});
  ASSERT_TRUE(layout.axes2.has_value());
  EXPECT_LE(layout.axes2->y_range().lo, 0.0);
  EXPECT_GE(layout.axes2->y_range().hi, 0.02);
  EXPECT_LE(layout.axes.y_range().lo, 1000.0);
  EXPECT_GE(layout.axes.y_range().hi, 1000.0);
  PngProbe png(path);
  // The right-axis line at x = 10 is at 0.01 on the right scale.
  const int x = static_cast<int>(layout.axes.px(10.0));
  const double row = line_row(png, x, *b.colour, static_cast<int>(layout.axes.frame().y) + 2,
                              static_cast<int>(layout.axes.frame().bottom()) - 2);
  ASSERT_GT(row, 0.0);
  EXPECT_NEAR(layout.axes2->data_y(row), 1e-3 * layout.axes.data_x(x + 0.5),
              1.0 / layout.axes2->scale_y());
}

// A fixed-velocity run's flow rate, 2.5e-3 with round-off of a few 1e-9: its axis spans at least
// 1 % of the value, so the noise stays within a pixel or two of a flat line instead of filling
// the frame with spikes; a series that does vary keeps its own (narrower) nice range.
TEST(SeriesPlot, FlatSeriesKeepsAMinimumRelativeSpan) {
  SeriesPlot plot;
  plot.title = "Flow rate";
  plot.grid = false;
  Series q;
  q.label = "flow rate";
  for (int i = 0; i <= 200; ++i) {
    q.x.push_back(1e-3 * i);
    q.y.push_back(2.5e-3 + ((i * 7919) % 11 - 5) * 1e-9);  // 2.499995e-3 ... 2.500005e-3
  }
  q.colour = rgb8(31, 119, 180);
  plot.series = {q};
  const auto path = testing::output_dir() / "flat_series.png";
  const SeriesLayout layout = render_series_plot(path, plot, {});
  const Range y = layout.axes.y_range();
  EXPECT_GE(y.span(), 0.01 * 2.5e-3 * (1 - 1e-12));
  EXPECT_LT(y.lo, 2.5e-3);
  EXPECT_GT(y.hi, 2.5e-3);
  EXPECT_LT(y.span(), 0.05 * 2.5e-3);  // not wider than it needs
  // The drawn line stays within 3 rows of the value's row over the whole run.
  PngProbe png(path);
  const double row_of_value = layout.axes.py(2.5e-3);
  for (double t : {0.03, 0.1, 0.17}) {
    const int x = static_cast<int>(layout.axes.px(t));
    const double row = line_row(png, x, *q.colour, static_cast<int>(layout.axes.frame().y) + 2,
                                static_cast<int>(layout.axes.frame().bottom()) - 2);
    ASSERT_GT(row, 0.0) << "no line at t = " << t;
    EXPECT_NEAR(row, row_of_value, 3.0) << "t = " << t;
  }
  // A genuine 20 % variation is drawn over (nearly) the whole frame, as before.
  EXPECT_EQ(with_minimum_relative_span({1.0, 1.2}, kMinimumRelativeSpan).lo, 1.0);
  EXPECT_EQ(with_minimum_relative_span({1.0, 1.2}, kMinimumRelativeSpan).hi, 1.2);
  const Range widened = with_minimum_relative_span({-3.0, -3.0}, 0.01);
  EXPECT_DOUBLE_EQ(widened.lo, -3.015);
  EXPECT_DOUBLE_EQ(widened.hi, -2.985);
}

TEST(CsvTable, ReadsColumnsByName) {
  const CsvTable t = CsvTable::parse(
      "# a comment\n time, pressure_drop,flow_rate\n0,1.5,2e-3\n0.001, 2.5 ,\n\n0.002,nan,4e-3\n",
      "series.csv");
  EXPECT_EQ(t.n_rows(), 3u);
  ASSERT_EQ(t.names().size(), 3u);
  EXPECT_EQ(t.names()[1], "pressure_drop");
  EXPECT_DOUBLE_EQ(t.column("time")[1], 0.001);
  EXPECT_DOUBLE_EQ(t.column("pressure_drop")[1], 2.5);
  EXPECT_TRUE(std::isnan(t.column("flow_rate")[1]));  // empty field: missing value
  EXPECT_TRUE(std::isnan(t.column("pressure_drop")[2]));
  EXPECT_DOUBLE_EQ(t.column("flow_rate")[2], 4e-3);
  EXPECT_TRUE(t.has("time"));
  EXPECT_FALSE(t.has("captured"));
}

TEST(CsvTable, RowStillBeingWrittenIsLeftOut) {
  const CsvTable t = CsvTable::parse("time,dp,q\n0,1,2\n0.1,3", "series.csv");
  EXPECT_EQ(t.n_rows(), 1u);
  // The same short row followed by a line break is an error: the file is malformed.
  EXPECT_THROW(CsvTable::parse("time,dp,q\n0,1,2\n0.1,3\n", "series.csv"), InputError);
}

TEST(CsvTable, ErrorsNameFileLineColumn) {
  try {
    CsvTable::parse("time,dp\n0,1\n0.1,abc\n", "series.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 5);
    EXPECT_NE(std::string(e.what()).find("'dp'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CsvTable::parse("time,dp\n0,1,2\n", "x.csv"), InputError);
  EXPECT_THROW(CsvTable::parse("time,time\n", "x.csv"), InputError);
  EXPECT_THROW(CsvTable::read("/nonexistent/series.csv"), InputError);
  const CsvTable t = CsvTable::parse("time,dp\n", "x.csv");
  try {
    (void)t.column("flow_rate");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time, dp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace frazil::render
