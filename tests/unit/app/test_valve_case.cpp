// A fluid case with a by-pass valve zone (tests/data/cases/bypass_valve/: [zone.valve] type =
// "valve" around a porous_medium filter, driven by its pressure difference; a valve monitor):
// the valve opens once, in the step whose end is the first with dp >= cracking_pressure, and
// the monitor and the log say when; the shut valve's flow is a leak; a run restarted from a
// checkpoint before the opening, or after it, ends as the uninterrupted run does, byte for byte
// (the valve's state and events are in the checkpoint). The physics of the valve is verified in
// tests/verification/fluid/test_valve.cpp; the mistakes a case can make with its keys in
// tests/data/bad/setup_valve_*.toml.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "cli_harness.hpp"
#include "render/csv_table.hpp"
#include "restart_harness.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using testing::run_in_process;
using testing::slurp;

const fs::path kCase = fs::path(FRAZIL_TEST_DATA_DIR) / "cases/bypass_valve/case.toml";
constexpr long kSteps = 60;

class ValveCase : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("frazil_valve_case_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static testing::CliResult run(long steps, const std::vector<std::string>& extra) {
    std::vector<std::string> args{"run", kCase.string(), "--set",
                                  fmt::format("time.steps={}", steps)};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_in_process(args, default_runners());
  }
  fs::path dir_;
};

TEST_F(ValveCase, OpensOnceWhenTheFilterDropReachesTheCrackingPressure) {
  const fs::path out = dir_ / "run";
  const auto r = run(kSteps, {"--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const render::CsvTable t = render::CsvTable::read(out / "monitors/bypass.csv");
  EXPECT_EQ(t.names(),
            (std::vector<std::string>{"time", "open", "pressure_difference", "flow_rate"}));
  ASSERT_EQ(t.n_rows(), static_cast<std::size_t>(kSteps));
  const auto& time = t.column("time");
  const auto& open = t.column("open");
  const auto& dp = t.column("pressure_difference");
  const auto& q = t.column("flow_rate");
  std::size_t first_open = t.n_rows();
  for (std::size_t k = 0; k < t.n_rows(); ++k) {
    if (open[k] == 1.0 && first_open == t.n_rows()) first_open = k;
    if (first_open == t.n_rows()) {
      EXPECT_EQ(open[k], 0.0);
      EXPECT_LT(dp[k], 100.0) << "t = " << time[k];
      // The shut valve's leak: 1e-7 of the open flow at the cracking pressure (~1e-4 m^2/s).
      EXPECT_LT(std::abs(q[k]), 1e-9) << "t = " << time[k];
    } else {
      EXPECT_EQ(open[k], 1.0) << "t = " << time[k];  // it never falls below 30 Pa here
    }
  }
  ASSERT_LT(first_open, t.n_rows());
  EXPECT_GE(dp[first_open], 100.0);
  // The filter's drop 2 R_f U(t) = 100 t Pa (plus the column's acceleration) crosses 100 Pa at
  // t = 1 s: the opening is there within a step.
  EXPECT_NEAR(time[first_open], 1.0, 0.02 + 1e-9);
  EXPECT_GT(q.back(), 0.0);  // it carries flow once open
  const std::string log = slurp(out / "log.txt");
  EXPECT_NE(log.find(fmt::format("valve valve: opened at t = {:.6g} s (step {})", time[first_open],
                                 first_open + 1)),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("valve valve: open at the end, 1 openings, 0 re-seatings"), std::string::npos)
      << log;
}

// pressure_patches: the valve senses the difference of the inlet's and the outlet's mean
// pressures, the same number a pressure_difference monitor on those patches records, row for row,
// and opens in the step whose end first has it >= cracking_pressure.
TEST_F(ValveCase, SensesBetweenTwoPatchesWhenAskedTo) {
  std::string text = slurp(kCase);
  const std::string zone_key = "pressure_zone = \"filter\"";
  const std::size_t at = text.find(zone_key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, zone_key.size(), "pressure_patches = [\"inlet\", \"outlet\"]");
  text += "\n[monitor.dp]\ntype = \"pressure_difference\"\npatches = [\"inlet\", \"outlet\"]\n";
  fs::copy_file(kCase.parent_path() / "bypass.geo", dir_ / "bypass.geo");
  std::ofstream(dir_ / "case.toml") << text;
  const fs::path out = dir_ / "run";
  const auto r = run_in_process(
      {"run", (dir_ / "case.toml").string(), "--set", "time.steps=60", "--out", out.string()},
      default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const render::CsvTable valve = render::CsvTable::read(out / "monitors/bypass.csv");
  const render::CsvTable dp = render::CsvTable::read(out / "monitors/dp.csv");
  ASSERT_EQ(valve.n_rows(), dp.n_rows());
  const auto& sensed = valve.column("pressure_difference");
  const auto& measured = dp.column("dp");
  const auto& open = valve.column("open");
  std::size_t first_open = valve.n_rows();
  for (std::size_t k = 0; k < valve.n_rows(); ++k) {
    EXPECT_DOUBLE_EQ(sensed[k], measured[k]) << "row " << k;
    if (first_open == valve.n_rows() && measured[k] >= 100.0) first_open = k;
    EXPECT_EQ(open[k], k >= first_open ? 1.0 : 0.0) << "row " << k;
  }
  EXPECT_LT(first_open, valve.n_rows());
  const std::string log = slurp(out / "log.txt");
  EXPECT_NE(log.find("across patches inlet - outlet"), std::string::npos) << log;
}

TEST_F(ValveCase, PressureZoneAndPressurePatchesAreNotBoth) {
  std::string text = slurp(kCase);
  text.replace(text.find("pressure_zone"), 0, "pressure_patches = [\"inlet\", \"outlet\"]\n");
  fs::copy_file(kCase.parent_path() / "bypass.geo", dir_ / "bypass.geo");
  std::ofstream(dir_ / "case.toml") << text;
  const auto r = run_in_process({"check", (dir_ / "case.toml").string()}, default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find("zone.valve.pressure_patches: give pressure_zone or pressure_patches, not both"),
      std::string::npos)
      << r.err;
}

TEST_F(ValveCase, RestartBeforeOrAfterTheOpeningIsBitIdentical) {
  const fs::path a = dir_ / "a";
  ASSERT_EQ(run(kSteps, {"--out", a.string()}).exit_code, 0);
  // Shut, then open at the checkpoint (steps where the fields are written, as at a run's end).
  for (const long at : {40L, 55L}) {
    const fs::path b = dir_ / fmt::format("b{}", at);
    ASSERT_EQ(run(at, {"--out", b.string()}).exit_code, 0);
    const auto r = run(kSteps, {"--restart", b.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    testing::expect_same_results(a, b, kSteps, 5);
  }
}

}  // namespace
}  // namespace frazil::app
