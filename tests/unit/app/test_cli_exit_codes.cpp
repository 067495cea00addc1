// The executable's contract: exit codes 0 / 2 / 1 and diagnostics on stderr in the
// "FILE:LINE:COL: error: MESSAGE" form, never a crash (each bad input of tests/data/bad/ in
// test_app_bad_input_catalogue.cpp).
#include <gtest/gtest.h>

#include "app/case_schema.hpp"
#include "cli_harness.hpp"
#include "core/config_doc.hpp"
#include "core/error.hpp"
#include "frazil/version.hpp"

namespace frazil::app {
namespace {

using testing::run_executable;
using testing::run_in_process;

const std::string kValid = std::string(FRAZIL_TEST_DATA_DIR) + "/cases/valid/";

TEST(CliExitCodes, VersionPrintsVersionAndGitHash) {
  const testing::CliResult r = run_executable({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("frazil ") + kVersion + " (git " + kGitHash + ")\n");
}

TEST(CliExitCodes, SchemaMarkdownIsTheDoc) {
  const testing::CliResult r = run_executable({"schema", "--markdown"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.out == config::schema_markdown(case_schema(), kRegenerateCaseFormat));
  const testing::CliResult text = run_executable({"schema"});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("dt        real [s], optional, > 0"), std::string::npos) << text.out;
}

TEST(CliExitCodes, CommandLineMistakesExitTwoWithOneLine) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{}, {"frobnicate"}, {"check"}, {"run", "a.toml", "--bogus"}}) {
    const testing::CliResult r = run_executable(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("frazil: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(CliExitCodes, MissingCaseFileExitsTwo) {
  const testing::CliResult r = run_executable({"check", "/nonexistent/case.toml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/nonexistent/case.toml: error: no such case file\n");
}

TEST(CliExitCodes, SolverWithoutRunnerNamesTheKeyAndTheAvailableSolvers) {
  const std::string file = kValid + "minimal.toml";
  const testing::CliResult r = run_executable({"run", file});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind(file + ":4:10: error: case.solver: no solver \"test_steps\"; "
                               "available solvers: fluid, coupled",
                        0),
            0u)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists("results/minimal")) << "nothing is written on failure";

  RunnerRegistry two;
  two.add("fluid_channel", "channel flow", [](RunContext&) {});
  two.add("filter", "filter clogging", [](RunContext&) {});
  const testing::CliResult listed = run_in_process({"check", file}, two);
  EXPECT_EQ(listed.exit_code, 2);
  EXPECT_NE(listed.err.find("available solvers: fluid_channel, filter\n"), std::string::npos)
      << listed.err;
}

TEST(CliExitCodes, FailedRunExitsOneAndInternalErrorsDoNotEscape) {
  const std::string out = (std::filesystem::temp_directory_path() / "frazil_cli_fail").string();
  RunnerRegistry runners;
  runners.add("test_steps", "throws", [](RunContext&) { throw RunError("diverged at step 3"); });
  const testing::CliResult failed =
      run_in_process({"run", kValid + "minimal.toml", "--out", out}, runners);
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_EQ(failed.err, "frazil: error: diverged at step 3\n");

  RunnerRegistry buggy;
  buggy.add("test_steps", "bug", [](RunContext&) { throw std::out_of_range("vector::at"); });
  const testing::CliResult internal =
      run_in_process({"run", kValid + "minimal.toml", "--out", out}, buggy);
  EXPECT_EQ(internal.exit_code, 1);
  EXPECT_EQ(internal.err, "frazil: internal error: vector::at\n");

  RunnerRegistry late_input;
  late_input.add("test_steps", "late input error", [](RunContext& context) {
    throw context.config.error_at("time.dt", "too large for this mesh");
  });
  const testing::CliResult input =
      run_in_process({"run", kValid + "minimal.toml", "--out", out}, late_input);
  EXPECT_EQ(input.exit_code, 2);
  EXPECT_EQ(input.err, kValid + "minimal.toml:7:6: error: time.dt: too large for this mesh\n");
  std::filesystem::remove_all(out);
}

TEST(CliExitCodes, UnwritableResultsFolderExitsOne) {
  RunnerRegistry runners;
  runners.add("test_steps", "no-op", [](RunContext&) {});
  const testing::CliResult r =
      run_in_process({"run", kValid + "minimal.toml", "--out", "/proc/frazil/results"}, runners);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(
      r.err.rfind("frazil: error: cannot create the results folder '/proc/frazil/results'", 0), 0u)
      << r.err;
}

}  // namespace
}  // namespace frazil::app
