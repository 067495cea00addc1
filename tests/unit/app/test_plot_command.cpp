// `frazil plot RESULTS_DIR` redraws every figure of a real (short) run from its VTK and CSV files
// alone: with figures/ removed it writes the same figures the run wrote (at the run's figure
// times and its end, from the resolved case.toml); --time picks the nearest
// saved snapshot, --all every one; a 3D run's maps are cuts (tests/unit/render for their
// geometry); wrong options are input errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "cli_harness.hpp"
#include "short_filter_run.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;

std::set<std::string> figure_names(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) names.insert(e.path().filename().string());
  }
  return names;
}

class PlotCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    results_ = fs::temp_directory_path() / ("frazil_plot_command_" + std::to_string(::getpid()));
    const testing::CliResult r = testing::short_filter_run(results_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(results_); }
  static testing::CliResult plot(std::vector<std::string> extra) {
    std::vector<std::string> args{"plot", results_.string(), "--width", "400"};
    args.insert(args.end(), extra.begin(), extra.end());
    return testing::run_in_process(args, default_runners());
  }
  static fs::path results_;
};
fs::path PlotCommand::results_;

TEST_F(PlotCommand, RedrawsEveryFigureOnceFiguresAreGone) {
  const std::set<std::string> by_the_run = figure_names(results_ / "figures");
  // The run's figures: series, counts, 2 fields and the contacts at 8, 16 and 24 ms, the panel.
  for (const char* f :
       {"pressure_drop.png", "particle_counts.png", "solid_fraction_t0.008.png",
        "velocity_magnitude_t0.016.png", "contacts_t0.024.png", "fields_panel.png"}) {
    EXPECT_TRUE(by_the_run.count(f)) << f;
  }
  fs::remove_all(results_ / "figures");
  // By default at the run's figure times, 8 and 16 ms, and at its end.
  const testing::CliResult r = plot({});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> redrawn = figure_names(results_ / "figures");
  std::set<std::string> expected = by_the_run;
  expected.erase("data");
  EXPECT_EQ(redrawn, expected);
  EXPECT_NE(r.out.find("snapshots at t = 0.008, 0.016, 0.024 s"), std::string::npos) << r.out;
}

TEST_F(PlotCommand, TakesTheNearestSavedSnapshotOrAll) {
  // 0.0131 is nearer 0.016 than 0.008.
  fs::remove_all(results_ / "figures");
  testing::CliResult r = plot({"--time", "0.0131"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(results_ / "figures" / "solid_fraction_t0.016.png"));
  EXPECT_FALSE(fs::exists(results_ / "figures" / "solid_fraction_t0.008.png"));
  EXPECT_FALSE(fs::exists(results_ / "figures" / "solid_fraction_t0.024.png"));
  EXPECT_NE(r.out.find("snapshots at t = 0.016 s"), std::string::npos) << r.out;
  r = plot({"--all", "--format", "svg"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* t : {"0.008", "0.016", "0.024"}) {
    EXPECT_TRUE(fs::exists(results_ / "figures" / (std::string("contacts_t") + t + ".svg"))) << t;
  }
}

TEST_F(PlotCommand, WrongOptionsAreInputErrors) {
  testing::CliResult r = plot({"--plane", "w"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--plane w"), std::string::npos) << r.err;
  r = plot({"--plane", "z=abc"});
  EXPECT_EQ(r.exit_code, 2);
  const fs::path empty =
      fs::temp_directory_path() / ("frazil_plot_empty_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  r = testing::run_in_process({"plot", empty.string()}, default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nothing to plot"), std::string::npos) << r.err;
  fs::remove_all(empty);
}

}  // namespace
}  // namespace frazil::app
