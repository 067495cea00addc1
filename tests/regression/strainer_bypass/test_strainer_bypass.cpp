// The strainer with a by-pass valve (cases/strainer_bypass), its first 0.9 s: the valve opens
// once the ice cake on the screen has raised the strainer's pressure drop past its cracking
// pressure, and ice then goes through the by-pass. Checked from the run's own files:
//  - the valve opens after the start-up (t > 0.1 s), at a pressure difference >= cracking;
//  - no particle crosses the valve during a step it was shut for (monitors/ice_through_bypass.csv
//    against monitors/bypass.csv). In this case the ice reaches the valve only once it is open,
//    so this guards the counting; the valve's zone holding particles while shut is tested in
//    tests/unit/coupling/test_coupling_particle_boundaries.cpp (AValveZoneShutsAndOpensByItsCut);
//  - ice crosses it once open, and every particle that escaped through the outlet went through
//    the by-pass (the screen stops all of them): escaped <= passed - returned.
// Labelled regression (a real run of 900 steps, about 60 s on one core).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/csv_table.hpp"
#include "unit/app/cli_harness.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
constexpr double kCracking = 500.0;  // Pa, the case's zone.valve.cracking_pressure

TEST(StrainerBypass, IceGoesThroughTheBypassOnlyOnceTheValveIsOpen) {
  const fs::path out = fs::temp_directory_path() / "frazil_strainer_bypass";
  fs::remove_all(out);
  const std::string kase = std::string(FRAZIL_SOURCE_DIR) + "/cases/strainer_bypass/case.toml";
  const testing::CliResult r = testing::run_executable(
      {"run", kase, "--out", out.string(), "--set", "time.steps=900", "--set", "output.vtk=false",
       "--set", "output.figures=false", "--set", "monitor.ice_through_bypass.every_steps=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const render::CsvTable valve = render::CsvTable::read(out / "monitors/bypass.csv");
  const render::CsvTable ice = render::CsvTable::read(out / "monitors/ice_through_bypass.csv");
  const render::CsvTable series = render::CsvTable::read(out / "series.csv");
  ASSERT_EQ(valve.n_rows(), ice.n_rows());
  const auto t = valve.column("time");
  const auto open = valve.column("open");
  const auto dp = valve.column("pressure_difference");
  const auto passed = ice.column("passed");
  const auto returned = ice.column("returned");

  std::size_t opened = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] > 0.1 && open[k] == 1 && open[k - 1] == 0 && opened == 0) opened = k;
  ASSERT_GT(opened, 0u) << "the valve never opened after the start-up";
  EXPECT_GE(dp[opened], kCracking);
  // A row's state holds from the next step on: a step k is shut when rows k - 1 and k say so.
  std::size_t shut_steps = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (open[k - 1] != 0) continue;
    ++shut_steps;
    EXPECT_EQ(passed[k], passed[k - 1]) << "a particle crossed the shut valve at t = " << t[k];
  }
  EXPECT_GT(shut_steps, 50u);
  EXPECT_GT(passed.back(), 0.0) << "no ice went through the open by-pass";
  EXPECT_LE(series.column("escaped").back(), passed.back() - returned.back());
}

}  // namespace
}  // namespace frazil::app
