// Runs side by side (run_comparison.hpp): each run's column becomes one series with its label,
// the data are the run's own, and a missing column is an error naming the run.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "png_probe.hpp"
#include "render/run_comparison.hpp"

namespace frazil::render {
namespace {

namespace fs = std::filesystem;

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

}  // namespace
}  // namespace frazil::render
