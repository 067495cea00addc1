// Monitor figures from a CSV alone (render/monitor_figures.hpp): the units and groups each
// monitor type's columns get, one file per group named monitor_<name>[_k], groups with nothing
// finite left out.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "render/monitor_figures.hpp"

namespace frazil::render {
namespace {

namespace fs = std::filesystem;

TEST(MonitorFigures, SpecsOfTheMonitorTypesFromTheirColumns) {
  const MonitorFigureSpec deposit = monitor_figure_spec(
      {"captured", "captured_mass", "thickness_mean", "thickness_max", "covered_fraction",
       "solid_fraction", "fuel_fraction", "pressure_difference", "zone_force"},
      2);
  EXPECT_EQ(deposit.units[1], "kg/m");
  EXPECT_EQ(deposit.units[8], "N/m");
  EXPECT_EQ(deposit.groups.size(), 6u);
  EXPECT_EQ(deposit.groups[2], (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(monitor_figure_spec({"q"}, 3).units, std::vector<std::string>{"m³/s"});
  EXPECT_EQ(monitor_figure_spec({"q"}, 2).units, std::vector<std::string>{"m²/s"});
  const MonitorFigureSpec valve =
      monitor_figure_spec({"open", "pressure_difference", "flow_rate"}, 3);
  EXPECT_EQ(valve.groups.size(), 3u);
  const MonitorFigureSpec probes =
      monitor_figure_spec({"ux_0", "uy_0", "pressure_0", "ux_1", "uy_1", "pressure_1"}, 3);
  EXPECT_EQ(probes.units[2], "Pa");
  ASSERT_EQ(probes.groups.size(), 2u);  // velocities together, pressures together
  EXPECT_EQ(probes.groups[0], (std::vector<std::size_t>{0, 1, 3, 4}));
  const MonitorFigureSpec other = monitor_figure_spec({"a", "b"}, 3);
  EXPECT_EQ(other.groups, (std::vector<std::vector<std::size_t>>{{0, 1}}));
}

TEST(MonitorFigures, SizeClassColumnsOfTheDepositAndPassageMonitors) {
  EXPECT_EQ(size_class_column("captured", 150e-6, 170e-6), "captured_r150_170um");
  EXPECT_EQ(size_class_column("passed_mass", 62.5e-6, 75e-6), "passed_mass_r62.5_75um");
  const auto edges = parse_size_class_column("passed_mass_r62.5_75um", "passed_mass");
  ASSERT_TRUE(edges);
  EXPECT_DOUBLE_EQ(edges->first, 62.5e-6);
  EXPECT_DOUBLE_EQ(edges->second, 75e-6);
  EXPECT_FALSE(parse_size_class_column("passed_mass_r62.5_75um", "passed"));
  EXPECT_FALSE(parse_size_class_column("captured_rx_75um", "captured"));
  EXPECT_FALSE(parse_size_class_column("captured_r1_2", "captured"));

  const MonitorFigureSpec deposit = monitor_figure_spec(
      {"captured", "captured_mass", "thickness_mean", "thickness_max", "covered_fraction",
       "solid_fraction", "fuel_fraction", "pressure_difference", "zone_force", "captured_r1_2um",
       "captured_r2_3um", "captured_mass_r1_2um", "captured_mass_r2_3um"},
      3);
  ASSERT_EQ(deposit.groups.size(), 8u);
  EXPECT_EQ(deposit.groups[6], (std::vector<std::size_t>{9, 10}));
  EXPECT_EQ(deposit.groups[7], (std::vector<std::size_t>{11, 12}));
  EXPECT_EQ(deposit.units[12], "kg");
  const MonitorFigureSpec passage = monitor_figure_spec(
      {"passed", "returned", "passed_mass", "returned_mass", "passed_r1_2um", "passed_mass_r1_2um"},
      2);
  EXPECT_EQ(passage.groups, (std::vector<std::vector<std::size_t>>{{0, 1}, {2, 3}, {4}, {5}}));
  EXPECT_EQ(passage.units[5], "kg/m");
}

TEST(MonitorFigures, OneFilePerGroupAndNoneForNothingFinite) {
  const fs::path dir =
      fs::temp_directory_path() / ("frazil_monitor_figures_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CsvTable t = CsvTable::parse(
      "time,velocity_l2,velocity_l2_relative,velocity_max,pressure_l2,pressure_max\n"
      "0.1,1,0.1,2,,\n0.2,0.5,0.05,1,,\n",
      "norms.csv");
  const auto files = draw_monitor_figures(
      t, "norms", monitor_figure_spec({t.names().begin() + 1, t.names().end()}, 2), dir, {}, false);
  ASSERT_EQ(files.size(), 1u);  // the pressure group holds no number
  EXPECT_EQ(files[0].filename(), "monitor_norms_1.png");
  EXPECT_TRUE(fs::exists(files[0]));
  const CsvTable dp = CsvTable::parse("time,dp\n0,1\n1,2\n", "dp.csv");
  const auto one = draw_monitor_figures(dp, "dp", monitor_figure_spec({"dp"}, 3), dir, {}, false);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].filename(), "monitor_dp.png");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace frazil::render
