// `frazil run` end to end with a test runner: the results folder, case.toml, log.txt,
// series.csv and the phase summary, and `frazil check` on the same case.
#include <gtest/gtest.h>

#include "app/case_schema.hpp"
#include "app/runner_registry.hpp"
#include "cli_harness.hpp"
#include "core/config_reader.hpp"
#include "core/progress.hpp"
#include "core/series_writer.hpp"
#include "frazil/version.hpp"

#include <spdlog/spdlog.h>

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using testing::run_in_process;
using testing::slurp;

const std::string kValid = std::string(FRAZIL_TEST_DATA_DIR) + "/cases/valid/";

// A runner that steps a clock: what a real runner does with the run infrastructure, minus
// the physics.
void step_clock(RunContext& context) {
  const TimeSettings time = read_time_settings(context.config);
  SeriesWriter series(context.results / "series.csv", {"time", "step"});
  ProgressBar progress(ProgressOptions{stderr, false, 5.0, 0.1});
  double t = 0.0;
  for (std::int64_t step = 1; time.fraction_done(step - 1, t) < 1.0; ++step) {
    auto timer = context.timers.scope("advance");
    t = static_cast<double>(step) * time.dt;
    series.set("time", t);
    series.set("step", static_cast<double>(step));
    series.end_row();
    progress.update(step, time.fraction_done(step, t));
  }
  progress.finish();
  spdlog::info("test runner reached t = {} s", t);
}

RunnerRegistry test_runners() {
  RunnerRegistry runners;
  runners.add("test_steps", "steps a clock (tests only)", &step_clock);
  return runners;
}

class RunCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() /
           ("frazil_run_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(out_);
  }
  void TearDown() override { fs::remove_all(out_); }
  fs::path out_;
};

TEST_F(RunCommandTest, WritesTheResultsFolder) {
  const testing::CliResult r = run_in_process(
      {"run", kValid + "minimal.toml", "--out", out_.string(), "--set", "time.steps=5"},
      test_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // series.csv: header and one row per step.
  EXPECT_EQ(slurp(out_ / "series.csv"), "time,step\n0.001,1\n0.002,2\n0.003,3\n0.004,4\n0.005,5\n");

  // case.toml: the resolved case, stamped, readable again with the override kept.
  const std::string resolved = slurp(out_ / "case.toml");
  EXPECT_NE(resolved.find(std::string("frazil ") + kVersion + " (git " + kGitHash + ")"),
            std::string::npos)
      << resolved;
  const auto again = config::read_case_file(case_schema(), out_ / "case.toml");
  EXPECT_EQ(again.get_int("time.steps"), 5);
  EXPECT_EQ(again.get_string("output.figure_format"), "png");

  // log.txt: the run's messages and the phase summary.
  const std::string log = slurp(out_ / "log.txt");
  EXPECT_NE(log.find("case 'minimal'"), std::string::npos) << log;
  EXPECT_NE(log.find("test runner reached t = 0.005 s"), std::string::npos) << log;
  const std::size_t row = log.find("\nadvance ");
  ASSERT_NE(row, std::string::npos) << log;
  std::istringstream summary(log.substr(row + 1));
  std::string phase;
  long calls = 0;
  summary >> phase >> calls;
  EXPECT_EQ(calls, 5) << log;

  // Only the expected files, no temporaries.
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(out_)) {
    files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"case.toml", "log.txt", "series.csv"}));
}

TEST_F(RunCommandTest, OutOverridesOutputDirectory) {
  const testing::CliResult r = run_in_process(
      {"run", kValid + "full.toml", "--out", out_.string(), "--set", "time.end_time=1e-3"},
      test_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out_ / "case.toml"));
  EXPECT_FALSE(fs::exists("out/full"));
}

TEST_F(RunCommandTest, CheckPrintsOkAndASummary) {
  const testing::CliResult r =
      run_in_process({"check", kValid + "minimal.toml", "--set", "time.dt=2e-3"}, test_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind(kValid + "minimal.toml: ok\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("solver test_steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("results  results/minimal"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 from the file, 1 from --set"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists("results/minimal")) << "check writes nothing";
}

TEST_F(RunCommandTest, CheckListsEveryProblem) {
  const std::string file = std::string(FRAZIL_TEST_DATA_DIR) + "/bad/case_out_of_range.toml";
  const testing::CliResult r = run_in_process(
      {"check", file, "--set", "time.dt=0", "--set", "physics.gravity=[1]"}, default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 3) << r.err;
}

}  // namespace
}  // namespace frazil::app
