// A diverging run stops with the last good state written (src/app/runners/fluid.cpp): a lid-driven
// cavity driven far beyond what SIMPLE without under-relaxation and three outer iterations can
// follow (lid 100 m/s, dt 10 s on 16 x 16 cells) reaches 2.5e7 m/s in its second step, with its
// normalised residuals still O(0.1) (it went non-finite in the fourth step). The run exits with
// code 1 and a message naming the step, the speed against the lid's, the cell and where it is; the
// state after the first step is a checkpoint that reads back and a fields.pvd entry; series.csv
// has the good step.
// The built-in filter case (src/app/runners/filter.cpp) does the same: pushed far beyond what its
// SIMPLE can follow (inlet 1000 m/s, dt 1000 s, three outer iterations without relaxation, the
// stall check off), its fluid goes non-finite; with a time step 50 times its own its particles
// would need far more sub-steps than allowed and the run stops naming the particle (a particle
// lost outside the mesh is named the same way, test_coupling_particle_faults.cpp). Either way the
// state after the last good step is a checkpoint that reads back, with finite values, and the last
// entry of fields.pvd and particles.pvd. The coupled runner on any mesh does the same for the
// channel given through named patches.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdio>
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
  EXPECT_NE(r.err.find("diverged at step 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at cell "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("centroid ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is more than 1000 times the largest speed the boundary conditions or the "
                       "initial field set, 100 m/s"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the last good state, after step 1 (t = 10 s)"), std::string::npos) << r.err;

  const fs::path checkpoint = io::checkpoint_path(results, 1);
  ASSERT_TRUE(fs::exists(checkpoint)) << r.err;
  const io::CheckpointFile good = io::CheckpointFile::read(checkpoint);
  EXPECT_EQ(good.integers("run.progress").front(), 1);
  for (Real p : good.reals("fluid.p")) EXPECT_TRUE(std::isfinite(p));

  EXPECT_EQ(testing::lines_of(results / "series.csv"), 2u);  // header and step 1
  const std::string pvd = testing::slurp(results / "fields.pvd");
  EXPECT_NE(pvd.find("timestep=\"10\""), std::string::npos) << pvd;
  fs::remove_all(dir);
}

// The number after `key` in `text` (-1 if there is none).
long number_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return -1;
  const std::size_t from = at + key.size();
  const std::string digits = text.substr(from, text.find_first_not_of("0123456789", from) - from);
  return digits.empty() ? -1 : std::stol(digits);
}

// The last good state of a failed filter-case run at `results`, `good` steps of `dt`: the
// checkpoint reads back with finite fluid and particle values, series.csv has the good steps, and
// the .pvd collections end at its time.
void expect_last_good_state(const fs::path& results, long good, double dt) {
  const fs::path checkpoint = io::checkpoint_path(results, good);
  ASSERT_TRUE(fs::exists(checkpoint));
  const io::CheckpointFile state = io::CheckpointFile::read(checkpoint);
  EXPECT_EQ(state.integers("run.progress").front(), good);
  for (Real p : state.reals("fluid.p")) ASSERT_TRUE(std::isfinite(p));
  for (Real x : state.reals("particles.position")) ASSERT_TRUE(std::isfinite(x));
  for (Real v : state.reals("particles.velocity")) ASSERT_TRUE(std::isfinite(v));
  EXPECT_EQ(testing::lines_of(results / "series.csv"), static_cast<std::size_t>(good) + 1);
  const std::string time = "timestep=\"" + fmt::format("{}", static_cast<double>(good) * dt) + "\"";
  for (const char* pvd : {"fields.pvd", "particles.pvd"}) {
    const std::string text = testing::slurp(results / pvd);
    const std::size_t last = text.rfind("<DataSet");
    ASSERT_NE(last, std::string::npos) << pvd;
    EXPECT_NE(text.find(time, last), std::string::npos) << pvd << ":\n" << text;
  }
}

TEST(DivergenceStop, TheFilterCaseWritesTheLastGoodStateWhenItsFluidDiverges) {
  const fs::path results = fs::temp_directory_path() / "frazil_divergence_stop_filter";
  fs::remove_all(results);
  const testing::CliResult r = testing::run_in_process(
      testing::tiny_filter_run(
          results, 60,
          {"time.dt=1000", "fluid.inlet_velocity=1000", "fluid.algorithm=\"simple\"",
           "fluid.relax_velocity=1.0", "fluid.relax_pressure=1.0", "fluid.max_outer_iterations=3",
           "injection.concentration_ppm=1e-6", "coupling.stall_steps=0", "output.figures=false",
           "output.every_steps=10"}),
      default_runners());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const long failed = number_after(r.err, "fluid: diverged at step ");
  ASSERT_GT(failed, 1) << r.err;
  EXPECT_NE(r.err.find(" at cell "), std::string::npos) << r.err;
  const std::string good = fmt::format("the last good state, after step {} (t = {:.6g} s)",
                                       failed - 1, 1000.0 * static_cast<double>(failed - 1));
  EXPECT_NE(r.err.find(good), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("and the last entries of fields.pvd and particles.pvd"), std::string::npos)
      << r.err;
  expect_last_good_state(results, failed - 1, 1000.0);
  fs::remove_all(results);
}

// The same channel given through named patches (cases/filter2d/case_any_mesh.toml, the coupled
// runner on any mesh, src/app/runners/coupled.cpp), pushed less far (inlet 100 m/s, dt 1 s, the
// default relaxation, three outer iterations): a few steps on, a cell is more than 1000 times
// faster than the inlet, a divergence though every value is finite.
TEST(DivergenceStop, ACoupledRunOnAnyMeshWritesTheLastGoodStateWhenItsFluidDiverges) {
  const fs::path results = fs::temp_directory_path() / "frazil_divergence_stop_any_mesh";
  fs::remove_all(results);
  std::vector<std::string> args{
      "run", std::string(FRAZIL_SOURCE_DIR) + "/cases/filter2d/case_any_mesh.toml", "--out",
      results.string()};
  for (const char* set :
       {"mesh.length=0.02", "mesh.height=0.01", "mesh.filter_x=0.01", "mesh.nx=20", "mesh.ny=10",
        "time.steps=60", "time.dt=1", "boundary.inlet.velocity=[100.0, 0.0, 0.0]",
        "fluid.algorithm=\"simple\"", "fluid.max_outer_iterations=3",
        "injector.ice.concentration_ppm=1e-6", "coupling.stall_steps=0", "output.figures=false",
        "output.every_steps=1"}) {
    args.push_back("--set");
    args.push_back(set);
  }
  const testing::CliResult r = testing::run_in_process(args, default_runners());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const long failed = number_after(r.err, "fluid: diverged at step ");
  ASSERT_GT(failed, 1) << r.err;
  EXPECT_NE(r.err.find("is more than 1000 times the largest speed the boundary conditions or the "
                       "initial field set, 100 m/s"),
            std::string::npos)
      << r.err;
  const std::string good = fmt::format("the last good state, after step {} (t = {:.6g} s)",
                                       failed - 1, static_cast<double>(failed - 1));
  EXPECT_NE(r.err.find(good), std::string::npos) << r.err;
  expect_last_good_state(results, failed - 1, 1.0);
  fs::remove_all(results);
}

// A time step far too long for the flow: at 1 m/s and dt = 0.05 s a particle would cross 678
// half radii in one step, 42 times the 16 sub-steps allowed. The run stops in its first particle
// stage naming the particle, the speed and what to change, with the state before the step
// written (the contact detection distance would otherwise span the channel; a 3D run grew past
// 10 GB so).
TEST(DivergenceStop, TheFilterCaseStopsWhenItsParticlesNeedFarMoreSubStepsThanAllowed) {
  const fs::path results = fs::temp_directory_path() / "frazil_divergence_stop_substeps";
  fs::remove_all(results);
  const testing::CliResult r = testing::run_in_process(
      testing::tiny_filter_run(results, 30,
                               {"time.dt=0.05", "fluid.inlet_velocity=1", "output.figures=false"}),
      default_runners());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::size_t at = r.err.find("coupling: step 1 (t = 0.05 s): the fluid at particle ");
  ASSERT_NE(at, std::string::npos) << r.err;
  long id = -1;
  double x = -1, y = -1, z = -1, speed = 0, needed = 0;
  ASSERT_EQ(std::sscanf(r.err.c_str() + at,
                        "coupling: step 1 (t = 0.05 s): the fluid at particle %ld at (%lf, %lf, "
                        "%lf) m moves at %lf m/s and needs %lf particle sub-steps (at most 16",
                        &id, &x, &y, &z, &speed, &needed),
            6)
      << r.err;
  EXPECT_GE(id, 0);
  EXPECT_TRUE(x >= 0 && x <= 0.02 && y >= 0 && y <= 0.01) << r.err;  // in the channel
  EXPECT_GT(speed, 0.9);  // the inlet's 1 m/s, give or take the wall layer
  EXPECT_GT(needed, 4 * 16);
  EXPECT_NE(r.err.find("time.dt is too long for this flow"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the last good state, after step 0 (t = 0 s)"), std::string::npos) << r.err;
  expect_last_good_state(results, 0, 0.05);
  fs::remove_all(results);
}

}  // namespace
}  // namespace frazil::app
