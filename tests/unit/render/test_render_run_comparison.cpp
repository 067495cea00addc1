// Runs side by side (run_comparison.hpp): each run's column becomes one series with its label,
// the data are the run's own, and a missing column is an error naming the run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "png_probe.hpp"
#include "render/run_comparison.hpp"

namespace frazil::render {
namespace {

namespace fs = std::filesystem;
using testing::line_row;

// A results folder whose series.csv has pressure_drop = slope * time at t = 0, 0.1, ..., 1.
fs::path fake_run(const std::string& name, double slope) {
  const fs::path dir = testing::output_dir() / "compare" / name;
  fs::create_directories(dir);
  std::ofstream out(dir / "series.csv");
  out << "time,pressure_drop,captured\n";
  for (int i = 0; i <= 10; ++i) out << 0.1 * i << ',' << slope * 0.1 * i << ',' << 3 * i << '\n';
  return dir;
}

TEST(RunComparison, OneSeriesPerRunWithItsLabelAndData) {
  const auto runs = read_compared_runs({fake_run("consistent", 2.0), fake_run("paper", 5.0)},
                                       {"consistent mode", "paper mode"});
  const SeriesPlot plot = comparison_plot(runs, "pressure_drop");
  ASSERT_EQ(plot.series.size(), 2u);
  EXPECT_EQ(plot.series[0].label, "consistent mode");
  EXPECT_EQ(plot.series[1].label, "paper mode");
  EXPECT_EQ(plot.y_unit, "Pa");
  ASSERT_EQ(plot.series[1].y.size(), 11u);
  EXPECT_DOUBLE_EQ(plot.series[1].x[10], 1.0);
  EXPECT_DOUBLE_EQ(plot.series[1].y[10], 5.0);
  EXPECT_DOUBLE_EQ(plot.series[0].y[10], 2.0);
}

TEST(RunComparison, LabelsDefaultToFolderNames) {
  const fs::path a = fake_run("run_a", 1.0);
  const auto runs = read_compared_runs({a.string() + "/", fake_run("run_b", 1.0)}, {});
  EXPECT_EQ(runs[0].label, "run_a");
  EXPECT_EQ(runs[1].label, "run_b");
  EXPECT_THROW(read_compared_runs({a}, {"one", "two"}), InputError);
}

TEST(RunComparison, WritesOneFigurePerColumn) {
  const auto runs = read_compared_runs({fake_run("c", 2.0), fake_run("p", 5.0)}, {});
  const fs::path out = testing::output_dir() / "compare" / "figures";
  fs::remove_all(out);
  FigureOptions o;
  o.width_px = 600;
  const auto files = draw_run_comparison(out, runs, {"pressure_drop", "captured"}, o);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "compare_pressure_drop.png");
  EXPECT_EQ(files[1].filename(), "compare_captured.png");
  for (const fs::path& f : files) {
    const testing::PngProbe png(f);
    EXPECT_EQ(png.width(), 600);
  }
}

TEST(RunComparison, MissingColumnNamesTheRunAndWritesNothing) {
  const auto runs = read_compared_runs({fake_run("c", 2.0)}, {"consistent"});
  const fs::path out = testing::output_dir() / "compare" / "none";
  fs::remove_all(out);
  try {
    draw_run_comparison(out, runs, {"pressure_drop", "bed_height"}, {});
    FAIL() << "accepted a missing column";
  } catch (const InputError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("run 'consistent' has no column 'bed_height'"), std::string::npos) << text;
    EXPECT_NE(text.find("time, pressure_drop, captured"), std::string::npos) << text;
  }
  EXPECT_FALSE(fs::exists(out / "compare_pressure_drop.png"));
}

// A results folder whose pressure_drop grows exponentially from dp0 at t = 0 to dp1 at t = 3 s
// (31 rows), like the filter case's modes: consistent 3 Pa -> 8 kPa, paper 40 Pa -> 5 MPa.
fs::path exponential_run(const std::string& name, double dp0, double dp1) {
  const fs::path dir = testing::output_dir() / "compare" / name;
  fs::create_directories(dir);
  std::ofstream out(dir / "series.csv");
  out << "time,pressure_drop,captured\n";
  for (int i = 0; i <= 30; ++i) {
    const double t = 0.1 * i;
    out << t << ',' << dp0 * std::pow(dp1 / dp0, t / 3.0) << ',' << 0 << '\n';
  }
  return dir;
}

TEST(RunComparison, LogYShowsBothModesOrdersOfMagnitudeApart) {
  const auto runs = read_compared_runs(
      {exponential_run("log_consistent", 3.0, 8000.0), exponential_run("log_paper", 40.0, 5e6)},
      {"consistent mode", "paper mode"});
  SeriesPlot plot = comparison_plot(runs, "pressure_drop", /*log_y=*/true);
  ASSERT_TRUE(plot.y_log);
  plot.grid = false;  // grid lines would blend with the lines
  plot.legend_corner = Corner::top_left;
  const fs::path path = testing::output_dir() / "compare" / "log_y.png";
  FigureOptions o;
  o.width_px = 800;
  const SeriesLayout layout = render_series_plot(path, plot, o);
  const Axes& ax = layout.axes;
  EXPECT_DOUBLE_EQ(ax.y_range().lo, 1.0);  // 3 Pa
  EXPECT_DOUBLE_EQ(ax.y_range().hi, 1e7);  // 5 MPa
  const testing::PngProbe png(path);
  const int y0 = static_cast<int>(ax.frame().y) + 2;
  const int y1 = static_cast<int>(ax.frame().bottom()) - 2;
  const Rgb consistent = palette_colour(0);
  // Where the axis says: Δp(t) = 3 (8000 / 3)^(t / 3) within one pixel (in decades). Columns
  // right of the legend, which takes the top-left corner.
  std::vector<double> rows;
  for (double t : {1.2, 2.0, 2.7}) {
    const int x = static_cast<int>(ax.px(t));
    const double row = line_row(png, x, consistent, y0, y1);
    ASSERT_GT(row, 0.0) << "no consistent-mode line at t = " << t;
    const double tx = ax.data_x(x + 0.5);
    EXPECT_NEAR(std::log10(ax.data_y(row)), std::log10(3.0 * std::pow(8000.0 / 3.0, tx / 3.0)),
                1.0 / ax.scale_y())
        << "t = " << t;
    rows.push_back(row);
  }
  // Readable: from t = 1.2 to 2.7 s the consistent curve climbs 1.7 of the 7 decades, a quarter
  // of the frame (on a linear axis up to 5 MPa it would rise by 0.07 % of it, a quarter of a
  // pixel).
  EXPECT_GT(rows.front() - rows.back(), 0.2 * ax.frame().h);
}

TEST(RunComparison, LogYNeedsAPositiveValueInEveryRun) {
  const auto runs =
      read_compared_runs({fake_run("log_ok", 2.0), fake_run("log_zero", 0.0)}, {"ok", "flat"});
  // "ok" is 0 only at t = 0: drawn from the next row on.
  EXPECT_NO_THROW(comparison_plot({runs[0]}, "pressure_drop", true));
  const fs::path out = testing::output_dir() / "compare" / "log_none";
  fs::remove_all(out);
  try {
    draw_run_comparison(out, runs, {"captured", "pressure_drop"}, {}, /*log_y=*/true);
    FAIL() << "accepted a column with no positive value";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run 'flat': column 'pressure_drop' has no positive"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(out / "compare_captured.png"));  // checked before any figure
}

TEST(RunComparison, LogYWritesTheFigures) {
  const auto runs = read_compared_runs(
      {exponential_run("log_c", 3.0, 8000.0), exponential_run("log_p", 40.0, 5e6)}, {});
  const fs::path out = testing::output_dir() / "compare" / "log_figures";
  fs::remove_all(out);
  FigureOptions o;
  o.width_px = 500;
  const auto files = draw_run_comparison(out, runs, {"pressure_drop"}, o, /*log_y=*/true);
  ASSERT_EQ(files.size(), 1u);
  const testing::PngProbe png(files[0]);
  EXPECT_EQ(png.width(), 500);
}

}  // namespace
}  // namespace frazil::render
