// A diverging run stops with the last good state written (src/app/runners/fluid.cpp): a lid-driven
// cavity driven far beyond what SIMPLE without under-relaxation and three outer iterations can
// follow (lid 100 m/s, dt 10 s on 16 x 16 cells) goes non-finite in its fourth step. The run exits
// with code 1 and a message naming the step, the field, the cell and where it is; the state after
// the third step is a checkpoint that reads back and a fields.pvd entry; series.csv has the three
// good steps.
#include <gtest/gtest.h>

#include <fstream>

#include "app/runner_registry.hpp"
#include "cli_harness.hpp"
#include "io/checkpoint_file.hpp"
#include "io/checkpoint_folder.hpp"
#include "restart_harness.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDiverging = R"(
[case]
name = "diverging"
solver = "fluid"
[time]
dt = 10.0
steps = 30
[output]
figures = false
[mesh]
generator = "channel"
length = 1.0
height = 1.0
nx = 16
ny = 16
[fluid]
density = 1.0
viscosity = 1e-4
algorithm = "simple"
relax_velocity = 1.0
relax_pressure = 1.0
max_outer_iterations = 3
[boundary.top]
type = "wall"
velocity = [100.0, 0.0, 0.0]
[boundary.bottom]
type = "wall"
[boundary.inlet]
type = "wall"
[boundary.outlet]
type = "wall"
)";

TEST(DivergenceStop, WritesTheLastGoodStateAndNamesWhereItFailed) {
  const fs::path dir = fs::temp_directory_path() / "frazil_divergence_stop";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << kDiverging;
  const fs::path results = dir / "results";
  const testing::CliResult r = testing::run_in_process(
      {"run", (dir / "case.toml").string(), "--out", results.string()}, default_runners());

  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("diverged at step 4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at cell "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("centroid ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the last good state, after step 3 (t = 30 s)"), std::string::npos) << r.err;

  const fs::path checkpoint = io::checkpoint_path(results, 3);
  ASSERT_TRUE(fs::exists(checkpoint)) << r.err;
  const io::CheckpointFile good = io::CheckpointFile::read(checkpoint);
  EXPECT_EQ(good.integers("run.progress").front(), 3);
  for (Real p : good.reals("fluid.p")) EXPECT_TRUE(std::isfinite(p));

  EXPECT_EQ(testing::lines_of(results / "series.csv"), 4u);  // header and steps 1-3
  const std::string pvd = testing::slurp(results / "fields.pvd");
  EXPECT_NE(pvd.find("timestep=\"30\""), std::string::npos) << pvd;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace frazil::app
