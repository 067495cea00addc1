// The coupled solver on any mesh (src/app/runners/coupled.cpp, setup/coupled_setup.hpp):
// - the paper's channel given through named patches, a filter zone and an injector
//   (cases/filter2d/case_any_mesh.toml) moves its particles exactly as the built-in filter case
//   (cases/filter2d/case.toml) does: the counts, the contact solver, the fluid's iterations and
//   residuals of every step are the same numbers, and so are the deposit's count and the
//   pressure drop and flow rate of the named-patch monitors; a restarted run writes the same
//   bytes as an uninterrupted one;
// - a 3D pipe with a filter disk (the mesh's faces and a collapsed plane hold the particles)
//   runs, balances its particle counts, and builds a deposit on the filter; on a coarser mesh, a
//   run of 20 steps restarted for 20 more, with particles in flight, captured and in contact at
//   the checkpoint, writes the same bytes as a run of 40 (series, monitors, VTK of the fields,
//   particles and contacts, final checkpoint);
// - `frazil check` finds the case's mistakes before a run: an injector on a patch the mesh does
//   not have, a deposit monitor on a zone that is not a filter, particles too large for the
//   cells, a sieve without its cut diameter.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "app/runner_registry.hpp"
#include "cli_harness.hpp"
#include "io/checkpoint_file.hpp"
#include "io/checkpoint_folder.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtk_reader.hpp"
#include "render/csv_table.hpp"
#include "render/deposit_map_figures.hpp"
#include "restart_harness.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using render::CsvTable;

const std::string kCases = std::string(FRAZIL_SOURCE_DIR) + "/cases/";

std::vector<double> values(const CsvTable& table, const char* column) {
  const auto c = table.column(column);
  return {c.begin(), c.end()};
}

// The channel of cli_harness.hpp's tiny_filter_run: 2 cm x 1 cm, 20 x 10 cells, filter at 1 cm,
// at 50 000 ppm so that a deposit forms within the run.
std::vector<std::string> shrunk(const std::string& kase, const fs::path& out, int steps,
                                const std::string& ppm_key) {
  return {"run",   kase,
          "--out", out.string(),
          "--set", "mesh.length=0.02",
          "--set", "mesh.height=0.01",
          "--set", "mesh.filter_x=0.01",
          "--set", "mesh.nx=20",
          "--set", "mesh.ny=10",
          "--set", "time.steps=" + std::to_string(steps),
          "--set", ppm_key + "=50000",
          "--set", "output.vtk=false",
          "--set", "output.figures=false"};
}

class CoupledAnyMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("frazil_coupled_any_mesh_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CoupledAnyMesh, TheChannelMovesItsParticlesAsTheFilterCase) {
  constexpr int kSteps = 160;  // the first particles reach the filter after about 100 steps
  const fs::path old_run = dir_ / "filter_case", new_run = dir_ / "any_mesh";
  const testing::CliResult a = testing::run_in_process(
      shrunk(kCases + "filter2d/case.toml", old_run, kSteps, "injection.concentration_ppm"),
      default_runners());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const testing::CliResult b =
      testing::run_in_process(shrunk(kCases + "filter2d/case_any_mesh.toml", new_run, kSteps,
                                     "injector.ice.concentration_ppm"),
                              default_runners());
  ASSERT_EQ(b.exit_code, 0) << b.err;

  const CsvTable old_series = CsvTable::read(old_run / "series.csv");
  const CsvTable new_series = CsvTable::read(new_run / "series.csv");
  ASSERT_EQ(old_series.n_rows(), static_cast<std::size_t>(kSteps));
  ASSERT_EQ(new_series.n_rows(), old_series.n_rows());
  for (const char* column :
       {"time", "outer_iterations", "residual_u", "residual_v", "residual_continuity", "injected",
        "escaped", "max_overlap", "contact_iterations", "max_alpha", "capped_cells", "substeps",
        "momentum_balance_error"}) {
    EXPECT_EQ(values(old_series, column), values(new_series, column)) << column;
  }
  const CsvTable cake = CsvTable::read(new_run / "monitors" / "cake.csv");
  EXPECT_EQ(values(old_series, "captured"), values(cake, "captured"));
  EXPECT_GT(cake.column("captured").back(), 0) << "no deposit formed: the test sees no contact";
  EXPECT_EQ(values(old_series, "pressure_drop"),
            values(CsvTable::read(new_run / "monitors" / "pressure_drop.csv"), "dp"));
  EXPECT_EQ(values(old_series, "flow_rate"),
            values(CsvTable::read(new_run / "monitors" / "flow.csv"), "q"));
}

TEST_F(CoupledAnyMesh, ARestartedRunWritesTheSameBytesAsAnUninterruptedOne) {
  // The deposit forms after about 100 steps: the restart at 120 carries contacts.
  const std::string kase = kCases + "filter2d/case_any_mesh.toml";
  auto args = [&](const fs::path& out, int steps) {
    std::vector<std::string> a = shrunk(kase, out, steps, "injector.ice.concentration_ppm");
    for (const char* extra : {"output.vtk=true", "output.every_steps=40"}) {
      a.push_back("--set");
      a.push_back(extra);
    }
    return a;
  };
  const fs::path whole = dir_ / "whole", parts = dir_ / "parts";
  const testing::CliResult a = testing::run_in_process(args(whole, 200), default_runners());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const testing::CliResult b = testing::run_in_process(args(parts, 120), default_runners());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::vector<std::string> again = args(parts, 200);
  again.push_back("--restart");
  again.push_back(parts.string());
  const testing::CliResult c = testing::run_in_process(again, default_runners());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(testing::slurp(parts / "log.txt").find("restart from"), std::string::npos);
  testing::expect_same_results(whole, parts, 200, 10);
  EXPECT_EQ(testing::lines_of(parts / "series.csv"), 201u);
  EXPECT_GT(CsvTable::read(parts / "monitors" / "cake.csv").column("captured").back(), 0);
}

TEST_F(CoupledAnyMesh, ACheckpointOfAnotherCaseIsRefusedNamingWhatDiffers) {
  const std::string kase = kCases + "filter2d/case_any_mesh.toml";
  const fs::path first = dir_ / "first";
  const testing::CliResult a = testing::run_in_process(
      shrunk(kase, first, 10, "injector.ice.concentration_ppm"), default_runners());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  std::vector<std::string> other = shrunk(kase, first, 20, "injector.ice.concentration_ppm");
  for (const char* extra : {"injector.ice.r_max=240e-6", "--restart"}) {
    if (std::string(extra) != "--restart") other.push_back("--set");
    other.push_back(extra);
  }
  other.push_back(first.string());
  const testing::CliResult b = testing::run_in_process(other, default_runners());
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_NE(b.err.find("injector.ice.radii"), std::string::npos) << b.err;
}

// The passage monitors' size classes are part of what the checkpoint counts: a restart with other
// classes is refused naming them.
TEST_F(CoupledAnyMesh, ACheckpointWithOtherSizeClassesIsRefused) {
  std::ofstream(dir_ / "case.toml") << testing::slurp(kCases + "filter2d/case_any_mesh.toml")
                                    << "\n[monitor.through]\ntype = \"passage\"\nzone = "
                                       "\"filter\"\nsize_classes = [1e-4, 2e-4, 3e-4]\n";
  const std::string kase = (dir_ / "case.toml").string();
  const fs::path first = dir_ / "first";
  const testing::CliResult a = testing::run_in_process(
      shrunk(kase, first, 10, "injector.ice.concentration_ppm"), default_runners());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const io::CheckpointFile at = io::CheckpointFile::read(io::checkpoint_path(first, 10));
  EXPECT_EQ(at.integers("passage.0.class_counts").size(), 2u);
  EXPECT_EQ(at.reals("passage.0.class_mass").size(), 2u);
  std::vector<std::string> other = shrunk(kase, first, 20, "injector.ice.concentration_ppm");
  for (const char* extra : {"--set", "monitor.through.size_classes=[1e-4, 3e-4]", "--restart"})
    other.push_back(extra);
  other.push_back(first.string());
  const testing::CliResult b = testing::run_in_process(other, default_runners());
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_NE(b.err.find("size classes"), std::string::npos) << b.err;
}

// A pipe of 25 mm diameter and 2 cm length with a filter disk 5 mm from the inlet, fuel at
// 0.2 m/s with 50 000 ppm of ice: the first particles reach the filter within the run.
constexpr const char* kPipe = R"(
[case]
name = "pipe_filter"
solver = "coupled"
[time]
dt = 1e-3
steps = 30
[output]
every_steps = 30
figures = false
[physics]
gravity = [0.0, -9.81, 0.0]
[mesh]
generator = "pipe"
diameter = 0.025
length = 0.02
size = 3e-3
filter_x = 0.005
[fluid]
density = 850.0
viscosity = 1e-3
[initial]
velocity = [0.2, 0.0, 0.0]
[boundary.inlet]
type = "velocity_inlet"
mean_speed = 0.2
[boundary.outlet]
type = "pressure_outlet"
[boundary.walls]
type = "wall"
[zone.filter]
type = "filter"
[injector.ice]
type = "patch"
patch = "inlet"
concentration_ppm = 50000.0
[monitor.cake]
type = "deposit"
zone = "filter"
)";

TEST_F(CoupledAnyMesh, APipeWithAFilterDiskRunsAndBuildsADeposit) {
  std::ofstream(dir_ / "case.toml") << kPipe;
  const fs::path results = dir_ / "results";
  const testing::CliResult r = testing::run_in_process(
      {"run", (dir_ / "case.toml").string(), "--out", results.string()}, default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable series = CsvTable::read(results / "series.csv");
  ASSERT_EQ(series.n_rows(), 30u);
  const std::vector<double> injected = values(series, "injected"),
                            in_domain = values(series, "in_domain"),
                            escaped = values(series, "escaped");
  EXPECT_GT(injected.back(), 100);
  for (std::size_t k = 0; k < series.n_rows(); ++k)
    EXPECT_EQ(injected[k], in_domain[k] + escaped[k]) << "row " << k;
  // Few leave, back through the inlet, pushed by the crowd there (the filter stops the others).
  EXPECT_LT(escaped.back(), injected.back() / 100);
  const CsvTable cake = CsvTable::read(results / "monitors" / "cake.csv");
  EXPECT_GT(cake.column("captured").back(), 0);
  EXPECT_GT(cake.column("thickness_max").back(), 2 * 150e-6);
  EXPECT_TRUE(fs::exists(results / "particles.pvd"));
  // The particles the deposit holds at the end are those of state 1 (captured) in the last
  // particles file.
  const std::vector<io::PvdEntry> snapshots = io::read_pvd(results / "particles.pvd");
  ASSERT_FALSE(snapshots.empty());
  const io::VtkDataSet cloud = io::read_vtk_xml(snapshots.back().file);
  const std::vector<double>& state = cloud.find_point_array("state")->values;
  EXPECT_EQ(std::count(state.begin(), state.end(), 1.0),
            static_cast<long>(cake.column("captured").back()));

  // The thickness map over the filter's faces, written with the VTK: its area-weighted mean is
  // the monitor's thickness_mean at that time, its largest value thickness_max.
  const std::vector<io::PvdEntry> maps = io::read_pvd(results / "deposit_cake.pvd");
  ASSERT_EQ(maps.size(), snapshots.size());
  const io::VtkDataSet map = io::read_vtk_xml(maps.back().file);
  EXPECT_GT(map.polys.size(), 20u);
  const std::vector<double>& h = map.find_cell_array("deposit_thickness")->values;
  EXPECT_DOUBLE_EQ(render::deposit_map_mean(map, "map"), cake.column("thickness_mean").back());
  EXPECT_DOUBLE_EQ(*std::max_element(h.begin(), h.end()), cake.column("thickness_max").back());
  // The size classes (by default 5 over the injector's [r_min, r_max]) hold every captured
  // particle and its mass.
  double count = 0, mass = 0;
  for (const std::string& c : cake.names()) {
    if (c.starts_with("captured_r")) count += cake.column(c).back();
    if (c.starts_with("captured_mass_r")) mass += cake.column(c).back();
  }
  EXPECT_EQ(cake.names().size(), 1u + 9u + 2u * 5u);
  EXPECT_TRUE(cake.has("captured_r150_170um") && cake.has("captured_mass_r230_250um"));
  EXPECT_EQ(count, cake.column("captured").back());
  EXPECT_NEAR(mass, cake.column("captured_mass").back(), 1e-12 * mass);

  // `frazil plot` draws the map seen along the filter's normal.
  const testing::CliResult plot =
      testing::run_in_process({"plot", results.string(), "--width", "400"}, default_runners());
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_TRUE(fs::exists(results / "figures" / "deposit_cake.png"));
}

// The pipe on 5 mm tetrahedra (some 700 cells) at 10 000 ppm, with the fluid's monitors too: the
// first particles reach the filter after about 17 steps; at step 20, where the checkpoint is,
// some 800 are in flight, some captured and in contact.
TEST_F(CoupledAnyMesh, APipeRestartedRunWritesTheSameBytesAsAnUninterruptedOne) {
  std::ofstream(dir_ / "case.toml") << kPipe << R"(
[monitor.dp]
type = "pressure_difference"
patches = ["inlet", "outlet"]
[monitor.flow]
type = "flow_rate"
patch = "outlet"
[monitor.through]
type = "passage"
zone = "filter"
size_classes = [1e-4, 2e-4, 3e-4]
)";
  auto args = [&](const fs::path& out, int steps) {
    return std::vector<std::string>{"run",   (dir_ / "case.toml").string(),
                                    "--out", out.string(),
                                    "--set", "mesh.size=5e-3",
                                    "--set", "injector.ice.concentration_ppm=10000",
                                    "--set", "output.every_steps=5",
                                    "--set", "time.steps=" + std::to_string(steps)};
  };
  const fs::path whole = dir_ / "whole", parts = dir_ / "parts";
  const testing::CliResult a = testing::run_in_process(args(whole, 40), default_runners());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const testing::CliResult b = testing::run_in_process(args(parts, 20), default_runners());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::vector<std::string> again = args(parts, 40);
  again.push_back("--restart");
  again.push_back(parts.string());
  const testing::CliResult c = testing::run_in_process(again, default_runners());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(testing::slurp(parts / "log.txt").find("restart from"), std::string::npos);

  // At the checkpoint: particles in flight, captured on the filter, contacts solved.
  const CsvTable series = CsvTable::read(whole / "series.csv");
  ASSERT_EQ(series.n_rows(), 40u);
  EXPECT_GT(series.column("in_domain")[19], 100);
  EXPECT_GT(series.column("contact_iterations")[19], 0);
  EXPECT_GT(CsvTable::read(whole / "monitors" / "cake.csv").column("captured")[19], 0);
  const io::CheckpointFile at = io::CheckpointFile::read(io::checkpoint_path(parts, 20));
  EXPECT_GT(at.integers("particles.id").size(), 100u);
  EXPECT_GT(at.reals("contact.multipliers").size(), 0u);

  // 4 monitors, 4 .pvd with 8 entries each (the fields, particles, contacts and the deposit
  // map), series.csv.
  EXPECT_EQ(io::read_pvd(whole / "deposit_cake.pvd").size(), 8u);
  EXPECT_EQ(at.integers("passage.0.class_counts").size(), 2u);
  testing::expect_same_results(whole, parts, 40, 4 + 4 * 9 + 1);
  EXPECT_EQ(testing::lines_of(parts / "series.csv"), 41u);
  EXPECT_EQ(testing::lines_of(parts / "monitors" / "dp.csv"), 41u);
}

// `frazil check` on the 3D pipe with one mistake each: the message names the key and says what
// is allowed.
struct BadCase {
  const char* name;
  const char* replace;  // text of kPipe to replace
  const char* with;
  const char* message;  // a part of the expected message
};

class CoupledAnyMeshCheck : public CoupledAnyMesh, public ::testing::WithParamInterface<BadCase> {};

TEST_P(CoupledAnyMeshCheck, RefusesTheCaseNamingTheKey) {
  const BadCase& c = GetParam();
  std::string text = kPipe;
  const std::size_t at = text.find(c.replace);
  ASSERT_NE(at, std::string::npos) << c.replace;
  text.replace(at, std::string(c.replace).size(), c.with);
  std::ofstream(dir_ / "case.toml") << text;
  const testing::CliResult r =
      testing::run_in_process({"check", (dir_ / "case.toml").string()}, default_runners());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("case.toml:"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Mistakes, CoupledAnyMeshCheck,
    ::testing::Values(
        BadCase{"InjectorOnAnUnknownPatch", "patch = \"inlet\"", "patch = \"inelt\"",
                "injector.ice.patch: the mesh has no patch 'inelt'; did you mean 'inlet'?"},
        BadCase{"DepositOnAZoneThatIsNoFilter", "zone = \"filter\"", "zone = \"screen\"",
                "monitor.cake.zone: 'screen' is not a filter zone (filters: filter)"},
        BadCase{"ParticlesLargerThanTheCells", "concentration_ppm = 50000.0",
                "concentration_ppm = 50000.0\nr_min = 1e-3\nr_max = 2e-3",
                "injector.ice.r_max: particles of radius up to 0.002 m do not fit"},
        BadCase{"SieveWithoutCutDiameter", "type = \"filter\"",
                "type = \"filter\"\nparticles = \"sieve\"",
                "zone.filter.particles: a sieve needs cut_diameter"},
        BadCase{"PassageOnAZoneThatIsNoFilterOrValve", "[monitor.cake]",
                "[monitor.through]\ntype = \"passage\"\nzone = \"walls\"\n\n[monitor.cake]",
                "monitor.through.zone: 'walls' is not a filter or valve zone (they are: filter)"},
        BadCase{"NoInjector",
                "[injector.ice]\ntype = \"patch\"\npatch = \"inlet\"\n"
                "concentration_ppm = 50000.0\n",
                "", "a coupled case needs at least one [injector.<name>] table"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace frazil::app
