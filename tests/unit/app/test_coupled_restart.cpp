// Checkpoints and restarts of the coupled runner (src/app/runners/filter.cpp,
// coupled_checkpoint.hpp) on the filter case shrunk to 2 cm x 1 cm: a run of 100 steps and a
// run of 50 steps restarted for 50 more write the same bytes (series.csv, every .pvd, .vtu and
// .vtp file, the final checkpoint; the figures and their data), in the consistent mode and in
// the paper mode with a pump inlet, with particles injected, captured and in contact at the
// checkpoint and the particles' re-sort by cell due in the first step after it; a checkpoint of
// another coupled case, with another number of injectors or of the fluid solver is refused
// naming what differs, and a coupled checkpoint is refused by the fluid solver; and a real
// `frazil run` stopped by SIGTERM exits 143 with the command that continues it, which then ends
// as the uninterrupted run does.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

#include "cli_harness.hpp"
#include "core/error.hpp"
#include "io/checkpoint_file.hpp"
#include "io/checkpoint_folder.hpp"
#include "render/csv_table.hpp"
#include "restart_harness.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using testing::run_in_process;
using testing::slurp;

// The filter 4 mm from the inlet, twice the inlet speed and 5 % of ice: particles reach the
// filter after about 10 steps and form a deposit of some 60 particles in contact by step 50,
// where the checkpoint is; CoupledSystem re-sorts the particles by cell at the start of step 51
// (coupling.reorder_interval = 50).
const std::vector<std::string> kDeposit{"mesh.filter_x=0.004", "fluid.inlet_velocity=0.2",
                                        "injection.concentration_ppm=50000",
                                        "output.every_steps=10"};

// A transient fluid case (solver = fluid) of the same size.
constexpr const char* kFluidCase = R"(
[case]
name = "channel_transient"
solver = "fluid"
[time]
dt = 0.001
steps = 4
[output]
figures = false
[mesh]
generator = "channel"
length = 0.02
height = 0.01
nx = 20
ny = 10
[fluid]
density = 850.0
viscosity = 1e-3
[boundary.inlet]
type = "velocity_inlet"
velocity = [0.1, 0.0, 0.0]
[boundary.outlet]
type = "pressure_outlet"
[boundary.top]
type = "wall"
[boundary.bottom]
type = "wall"
)";

// Row `row` (1: the first step) of series.csv as numbers, by column name.
double series_value(const fs::path& csv, std::size_t row, const std::string& name) {
  return render::CsvTable::read(csv).column(name)[row - 1];
}

class CoupledRestart : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("frazil_coupled_restart_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::vector<std::string> args(const fs::path& results, int steps,
                                       const std::vector<std::string>& sets,
                                       const std::vector<std::string>& extra = {}) {
    std::vector<std::string> all = kDeposit;
    all.insert(all.end(), sets.begin(), sets.end());
    std::vector<std::string> a = testing::tiny_filter_run(results, steps, all);
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  static testing::CliResult run(const fs::path& results, int steps,
                                const std::vector<std::string>& sets = {},
                                const std::vector<std::string>& extra = {}) {
    return run_in_process(args(results, steps, sets, extra), default_runners());
  }

  // At the checkpoint of step `step`: particles in flight, captured and in contact.
  static void expect_a_deposit(const fs::path& results, long step) {
    const fs::path csv = results / "series.csv";
    EXPECT_GT(series_value(csv, static_cast<std::size_t>(step), "in_domain"), 0);
    EXPECT_GT(series_value(csv, static_cast<std::size_t>(step), "captured"), 20);
    EXPECT_GT(series_value(csv, static_cast<std::size_t>(step), "contact_iterations"), 0);
    const io::CheckpointFile c = io::CheckpointFile::read(io::checkpoint_path(results, step));
    EXPECT_GT(c.reals("contact.multipliers").size(), 20u);
    EXPECT_GT(c.reals("contact.network_force").size(), 20u);
    EXPECT_GT(c.integers("particles.id").size(), 20u);
  }

  // Runs 100 steps in a, 50 steps in b, then continues b to 100 steps.
  void expect_bit_identical_restart(const std::vector<std::string>& sets) {
    const fs::path a = dir_ / "a", b = dir_ / "b";
    const auto ra = run(a, 100, sets);
    ASSERT_EQ(ra.exit_code, 0) << ra.err;
    ASSERT_EQ(run(b, 50, sets).exit_code, 0);
    expect_a_deposit(b, 50);
    const auto r = run(b, 100, sets, {"--restart", b.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(slurp(b / "log.txt").find("restart from"), std::string::npos);
    EXPECT_EQ(testing::lines_of(b / "series.csv"), 101u);
    testing::expect_same_results(a, b, 100, 10);
  }

  fs::path dir_;
};

TEST_F(CoupledRestart, RestartIsBitIdenticalInConsistentMode) {
  expect_bit_identical_restart({"output.figures=false"});
}

// With the figures: the first run's end (50 ms, not a figure time) leaves figure data and
// figures that the restart drops, and those of 30 ms stay.
TEST_F(CoupledRestart, RestartIsBitIdenticalInPaperModeWithAPumpInletAndFigures) {
  expect_bit_identical_restart({"coupling.mode=\"paper\"", "inlet.kind=\"pump_curve\"",
                                "inlet.pump_dp0=20000", "inlet.pump_q0=4e-3",
                                "output.figure_times=[0.03, 0.08]"});
}

TEST_F(CoupledRestart, RefusesACheckpointOfAnotherCaseAndAllowsNewEndAndOutput) {
  const fs::path b = dir_ / "b";
  ASSERT_EQ(run(b, 10, {"output.figures=false"}).exit_code, 0);
  const auto other = run(b, 20, {"mesh.nx=10", "coupling.mode=\"paper\"", "output.figures=false"},
                         {"--restart", b.string()});
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find(io::checkpoint_path(b, 10).string()), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("from another case"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("mesh.cells is 200 there, 100 here"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("coupling.mode is consistent there, paper here"), std::string::npos)
      << other.err;
  EXPECT_EQ(other.err.find("mesh.dimension"), std::string::npos) << other.err;
  EXPECT_EQ(testing::lines_of(b / "series.csv"), 11u);  // nothing was written

  const auto done = run(b, 10, {"output.figures=false"}, {"--restart", b.string()});
  EXPECT_EQ(done.exit_code, 2);
  EXPECT_NE(done.err.find("nothing to continue"), std::string::npos) << done.err;

  const auto longer =
      run(b, 15, {"output.every_steps=1", "output.vtk=false"}, {"--restart", b.string()});
  EXPECT_EQ(longer.exit_code, 0) << longer.err;
  EXPECT_EQ(testing::lines_of(b / "series.csv"), 16u);  // header + 15 steps
}

// The checkpoint's copy with a second injector: its records injection.1.* and the count in the
// case identity.
io::CheckpointFile with_a_second_injector(const io::CheckpointFile& c) {
  io::CheckpointFile out;
  for (const std::string& name : c.names()) {
    if (name == "case.identity") {
      std::string text = c.text(name);
      const std::string one = "injection.injectors = 1\n";
      const std::size_t at = text.find(one);
      EXPECT_NE(at, std::string::npos) << text;
      if (at != std::string::npos) text.replace(at, one.size(), "injection.injectors = 2\n");
      out.add_text(name, text);
      continue;
    }
    // The record's type: text, reals or integers, whichever reads.
    const auto copy = [&](const std::string& to) {
      try {
        out.add(to, c.reals(name));
      } catch (const InputError&) {
        try {
          out.add(to, c.integers(name));
        } catch (const InputError&) {
          out.add_text(to, c.text(name));
        }
      }
    };
    copy(name);
    if (name.rfind("injection.0.", 0) == 0) copy("injection.1." + name.substr(12));
  }
  return out;
}

TEST_F(CoupledRestart, RefusesACheckpointWithAnotherNumberOfInjectors) {
  const fs::path b = dir_ / "b";
  ASSERT_EQ(run(b, 10, {"output.figures=false"}).exit_code, 0);
  const fs::path file = io::checkpoint_path(b, 10);
  const io::CheckpointFile c = io::CheckpointFile::read(file);
  EXPECT_TRUE(c.has("injection.0.random"));
  EXPECT_TRUE(c.has("injection.0.volumes"));
  EXPECT_TRUE(c.has("injection.0.counters"));
  EXPECT_FALSE(c.has("injection.1.random"));
  with_a_second_injector(c).write(file);
  const auto r = run(b, 20, {"output.figures=false"}, {"--restart", b.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("injection.injectors is 2 there, 1 here"), std::string::npos) << r.err;
  EXPECT_EQ(testing::lines_of(b / "series.csv"), 11u);  // nothing was written
}

TEST_F(CoupledRestart, CheckpointsOfTheFluidAndTheCoupledSolverAreNotInterchangeable) {
  const fs::path kase = dir_ / "channel_transient.toml", f = dir_ / "f", c = dir_ / "c";
  std::ofstream(kase) << kFluidCase;
  const auto fluid = run_in_process({"run", kase.string(), "--out", f.string()}, default_runners());
  ASSERT_EQ(fluid.exit_code, 0) << fluid.err;
  ASSERT_EQ(run(c, 4, {"output.figures=false"}).exit_code, 0);

  const auto coupled_from_fluid = run(f, 8, {"output.figures=false"}, {"--restart", f.string()});
  EXPECT_EQ(coupled_from_fluid.exit_code, 2);
  EXPECT_NE(coupled_from_fluid.err.find(io::checkpoint_path(f, 4).string()), std::string::npos)
      << coupled_from_fluid.err;
  EXPECT_NE(coupled_from_fluid.err.find("solver is fluid there, coupled here"), std::string::npos)
      << coupled_from_fluid.err;

  const auto fluid_from_coupled = run_in_process(
      {"run", kase.string(), "--set", "time.steps=8", "--restart", c.string()}, default_runners());
  EXPECT_EQ(fluid_from_coupled.exit_code, 2);
  EXPECT_NE(fluid_from_coupled.err.find("solver is coupled there, fluid here"), std::string::npos)
      << fluid_from_coupled.err;
  EXPECT_EQ(testing::lines_of(c / "series.csv"), 5u);  // nothing was written
}

TEST_F(CoupledRestart, SigtermWritesACheckpointAndTheRestartEndsAsAnUninterruptedRun) {
  // The filter at mid-length and the case's own 1 % of ice: a slower deposit, stable for the
  // 400 steps.
  const fs::path a = dir_ / "a", b = dir_ / "b";
  const std::vector<std::string> sets{"output.figures=false", "output.every_steps=50"};
  const int steps = 400;
  const auto ra = run_in_process(testing::tiny_filter_run(a, steps, sets), default_runners());
  ASSERT_EQ(ra.exit_code, 0) << ra.err;

  const std::vector<std::string> command = testing::tiny_filter_run(b, steps, sets);
  const pid_t pid = testing::spawn(command, dir_ / "out.txt", dir_ / "err.txt");
  ASSERT_GT(pid, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (testing::lines_of(b / "series.csv") < 120 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::string err = slurp(dir_ / "err.txt");
  EXPECT_NE(err.find("interrupted by SIGTERM after step"), std::string::npos) << err;
  const std::size_t steps_done = testing::lines_of(b / "series.csv") - 1;
  EXPECT_LT(steps_done, static_cast<std::size_t>(steps)) << "the run ended before the signal";
  EXPECT_TRUE(fs::exists(io::checkpoint_path(b, static_cast<std::int64_t>(steps_done))));

  // The message's command, as given, continues the run.
  const std::string key = "continue with: frazil run ";
  const std::size_t at = err.find(key);
  ASSERT_NE(at, std::string::npos) << err;
  const std::string continued = err.substr(at + key.size(), err.find('\n', at) - at - key.size());
  EXPECT_NE(continued.find(" --restart " + b.string()), std::string::npos) << continued;
  std::vector<std::string> restart = command;
  restart.insert(restart.end(), {"--restart", b.string()});
  const auto resumed = run_in_process(restart, default_runners());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  testing::expect_same_results(a, b, steps, 10);
}

}  // namespace
}  // namespace frazil::app
