// The fluid cases (solver = "fluid", src/app/runners/fluid.cpp) run from their case files on
// tiny meshes (--set): every case file passes `frazil check`; a run writes series.csv
// (residuals), fields.pvd with velocity and pressure, the velocity-magnitude figure (2D) and
// its monitors, whose values are compared with the exact solutions: Poiseuille is exact
// (references.md §4: error, pressure drop, wall shear, flow rate), Kovasznay's error falls at
// second order on refinement (references.md §2), the cavity is compared with Ghia's tables
// (references.md §1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "fluid_runner_fixture.hpp"
#include "mesh_gmsh/generate.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using testing::run_in_process;
using testing::slurp;

TEST_F(FluidRunners, EveryCaseFilePassesCheck) {
  for (const char* name :
       {"cavity", "poiseuille", "kovasznay", "channel3d", "pipe_screen", "filter2d"}) {
    const auto r = run_in_process({"check", kCases + name + "/case.toml"}, default_runners());
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  }
}

// Plane Poiseuille flow is reproduced exactly at the cell centroids by the linear
// reconstruction (the error is the steady solve's tolerance, 1e-9), on a coarse and a finer mesh.
TEST_F(FluidRunners, PoiseuilleWritesResultsAndIsExact) {
  const auto a = run("poiseuille", out_ / "a", {"mesh.nx=8", "mesh.ny=4"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run("poiseuille", out_ / "b", {"mesh.nx=16", "mesh.ny=8"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const fs::path& o = out_ / "b";
  const std::string series = slurp(o / "series.csv");
  EXPECT_EQ(series.rfind("iteration,residual_u,residual_v,residual_w,residual_continuity", 0), 0u)
      << series.substr(0, 200);
  EXPECT_GT(std::count(series.begin(), series.end(), '\n'), 2);
  EXPECT_NE(slurp(o / "fields.pvd").find("fields/fields_00000.vtu"), std::string::npos);
  const std::string vtu = slurp(o / "fields" / "fields_00000.vtu");
  for (const char* array : {"\"velocity\"", "\"pressure\""})
    EXPECT_NE(vtu.find(std::string("Name=") + array), std::string::npos) << array;
  bool speed_figure = false;
  for (const auto& e : fs::directory_iterator(o / "figures"))
    speed_figure |= e.path().filename().string().rfind("velocity_magnitude", 0) == 0;
  EXPECT_TRUE(speed_figure);
  // U_mean = 1 m/s: the logged L2 error is relative to it.
  EXPECT_LT(logged_velocity_error(out_ / "a"), 1e-6);
  EXPECT_LT(logged_velocity_error(o), 1e-6);
  // The monitors against the exact solution: dp = 12 mu U L / H^2 = 2.4 Pa, wall shear
  // 6 mu U L / H = 1.2 N/m along +x, outflow U H = 1 m^2/s (to the inlet's quadrature).
  auto error = last_row(o / "monitors" / "error.csv");
  EXPECT_LT(error["velocity_max"], 1e-6);
  EXPECT_LT(error["pressure_max"], 1e-6);
  EXPECT_NEAR(last_row(o / "monitors" / "pressure_drop.csv")["dp"], 2.4, 1e-6);
  auto wall = last_row(o / "monitors" / "wall_shear.csv");
  EXPECT_NEAR(wall["fx"], 1.2, 1e-5);
  EXPECT_NEAR(wall["fx_v"], 1.2, 1e-5);
  EXPECT_NEAR(wall["cd"], 2 * 1.2, 2e-5);  // 2 F / (rho U^2 L), rho = U = L = 1
  // The inlet carries the parabola at its n face centroids: U H (1 + 1 / (2 n^2)), n = 8.
  EXPECT_NEAR(last_row(o / "monitors" / "outflow.csv")["q"], 1.0 + 1.0 / 128.0, 1e-9);
  bool monitor_figure = false;
  for (const auto& e : fs::directory_iterator(o / "figures"))
    monitor_figure |= e.path().filename().string().rfind("monitor_wall_shear", 0) == 0;
  EXPECT_TRUE(monitor_figure);
}

TEST_F(FluidRunners, KovasznayErrorFallsAtSecondOrder) {
  const auto a = run("kovasznay", out_ / "a", {"mesh.nx=12", "mesh.ny=16", "output.figures=false"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run("kovasznay", out_ / "b", {"mesh.nx=24", "mesh.ny=32", "output.figures=false"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const double ea = logged_velocity_error(out_ / "a"), eb = logged_velocity_error(out_ / "b");
  EXPECT_GE(std::log2(ea / eb), 1.5) << ea << " -> " << eb;
  EXPECT_NE(slurp(out_ / "b" / "log.txt").find("pressure L2"), std::string::npos);
}

// fluid.order reaches the solver: the cubic MLS reconstruction (degree 3, scheme order 4)
// converges faster than order 2 on the same meshes (docs/validation/fluid.md: 4.3 on finer ones).
TEST_F(FluidRunners, KovasznayDegreeThreeConvergesFasterThanSecondOrder) {
  const std::vector<std::string> coarse{"mesh.nx=12", "mesh.ny=16", "output.figures=false",
                                        "fluid.order=3"};
  const std::vector<std::string> fine{"mesh.nx=24", "mesh.ny=32", "output.figures=false",
                                      "fluid.order=3"};
  const auto a = run("kovasznay", out_ / "a", coarse);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run("kovasznay", out_ / "b", fine);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(slurp(out_ / "b" / "log.txt").find("MLS degree 3"), std::string::npos);
  const double ea = logged_velocity_error(out_ / "a"), eb = logged_velocity_error(out_ / "b");
  std::printf("kovasznay degree 3: velocity L2 %.3e -> %.3e, order %.2f\n", ea, eb,
              std::log2(ea / eb));
  EXPECT_GE(std::log2(ea / eb), 3.0) << ea << " -> " << eb;
}

// The line monitors compare the centrelines with Ghia's tables; on 32^2 at order 1 the
// difference is below 0.03 (0.005 / 0.009 on 64^2, docs/validation/fluid.md).
TEST_F(FluidRunners, CavityComparesWithGhia) {
  const auto r =
      run("cavity", out_,
          {"mesh.nx=32", "mesh.ny=32", "fluid.outer_tolerance=1e-5", "output.figures=false"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(logged_number(out_, "max |ux - reference| = "), 0.03);
  EXPECT_LT(logged_number(out_, "max |uy - reference| = "), 0.03);
  // One sampled line per recording: the converged state only.
  EXPECT_TRUE(
      fs::exists(out_ / "monitors" / "vertical_centreline" / "vertical_centreline_00000.csv"));
  EXPECT_FALSE(
      fs::exists(out_ / "monitors" / "vertical_centreline" / "vertical_centreline_00001.csv"));
}

TEST_F(FluidRunners, Channel3dStepsInTime) {
  const auto r =
      run("channel3d", out_,
          {"mesh.nx=6", "mesh.ny=4", "mesh.nz=4", "time.steps=4", "output.every_steps=2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string series = slurp(out_ / "series.csv");
  EXPECT_EQ(std::count(series.begin(), series.end(), '\n'), 5) << series;  // header + 4 steps
  EXPECT_EQ(series.rfind("time,outer_iterations,residual_u", 0), 0u);
  const std::string dp = slurp(out_ / "monitors" / "pressure_drop.csv");
  EXPECT_EQ(std::count(dp.begin(), dp.end(), '\n'), 5) << dp;  // every step
  const std::string force = slurp(out_ / "monitors" / "wall_force.csv");
  EXPECT_EQ(std::count(force.begin(), force.end(), '\n'), 2) << force;  // every 10: the last
  // The duct's outflow is its inflow (to the pressure solve's tolerance).
  const double q_out = last_row(out_ / "monitors" / "outflow.csv")["q"];
  const double q_in = last_row(out_ / "monitors" / "inflow.csv")["q"];
  EXPECT_GT(q_out, 0.0);
  EXPECT_NEAR(q_out, -q_in, 1e-9 * q_out);
  const std::string pvd = slurp(out_ / "fields.pvd");
  EXPECT_NE(pvd.find("fields_00001.vtu"), std::string::npos) << pvd;  // steps 2 and 4
  EXPECT_EQ(pvd.find("fields_00002.vtu"), std::string::npos) << pvd;
}

// A baffle zone of a Gmsh geometry (tests/data/cases/baffle: a plate across the lower half of a
// channel) is cut into two wall patches: the flow goes over the plate, none goes through it.
TEST_F(FluidRunners, BaffleIsAWallInTheFlow) {
  const std::string file = std::string(FRAZIL_TEST_DATA_DIR) + "/cases/baffle/case.toml";
  const auto r = run_in_process(
      {"run", file, "--out", out_.string(), "--set", "output.figures=false"}, default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(out_ / "log.txt").find("plate_a (5 faces), plate_b (5 faces)"),
            std::string::npos);
  const double q_in = last_row(out_ / "monitors" / "inflow.csv")["q"];
  EXPECT_NEAR(last_row(out_ / "monitors" / "outflow.csv")["q"], -q_in, 1e-9);
  auto probes = last_row(out_ / "monitors" / "below_plate.csv");
  EXPECT_LT(std::abs(probes["ux_0"]), 0.01);  // in front of the plate: blocked
  EXPECT_GT(probes["ux_2"], 1.5 * (-q_in));   // above it: the whole flow in half the height
  EXPECT_GT(last_row(out_ / "monitors" / "plate_force.csv")["fx"], 0.0);  // dragged downstream
}

// cases/pipe_screen on a coarse mesh: the pump settles where its curve dp0 (1 - (Q/Q0)^2) meets
// the system, whose resistance is the screen's Darcy jump mu t / (K A) plus Hagen-Poiseuille
// 8 mu L / (pi R^4) (A the meshed inlet's area, the flux the jump sees). Entrance losses are not
// in that sum: 0.06 % of the resistance on the case's own mesh, hence the 0.5 % tolerance.
TEST_F(FluidRunners, PipeScreenSettlesAtThePumpsOperatingPoint) {
  const auto r =
      run("pipe_screen", out_,
          {"mesh.size=5e-3", "time.steps=60", "output.figures=false", "output.vtk=false"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  mesh_gmsh::GmshPipeSpec spec;
  spec.diameter = 0.025;
  spec.length = 0.1;
  spec.cell_size = 5e-3;
  spec.filter_x = 0.05;
  const mesh::Mesh m = mesh_gmsh::make_gmsh_pipe_3d(spec);
  const mesh::Patch& inlet = *m.find_patch("inlet");
  double area = 0.0;
  for (Index f = inlet.start; f < inlet.start + inlet.size; ++f) area += m.face_area(f);
  const double mu = 1e-3, t = 1e-3, k = 1e-10, radius = 0.0125, length = 0.1;
  const double resistance = mu * t / (k * area) + 8 * mu * length / (M_PI * std::pow(radius, 4));
  const double dp0 = 3000.0, q0 = 7.5e-5, a = dp0 / (q0 * q0);
  const double q = (-resistance + std::sqrt(resistance * resistance + 4 * a * dp0)) / (2 * a);
  const double q_run = last_row(out_ / "monitors" / "flow.csv")["q"];
  EXPECT_NEAR(q_run, q, 5e-3 * q) << "analytic operating point " << q;
  // The screen carries the system's pressure drop, to the same tolerance.
  EXPECT_NEAR(last_row(out_ / "monitors" / "screen.csv")["dp"], mu * t / (k * area) * q,
              5e-3 * mu * t / (k * area) * q);
  // The screen passes the outflow, to the mass imbalance the step's pressure solves leave.
  EXPECT_NEAR(last_row(out_ / "monitors" / "screen_flow.csv")["q"], q_run, 1e-6 * q_run);
}

// A total-pressure inlet (a tank at p0, tests/data/cases/total_pressure) drives plug flow
// through a Darcy screen of resistance R = mu t / K: p0 - rho U^2 / 2 = R U.
TEST_F(FluidRunners, TotalPressureInletDrivesTheFlowThroughAScreen) {
  const std::string file = std::string(FRAZIL_TEST_DATA_DIR) + "/cases/total_pressure/case.toml";
  const auto r = run_in_process(
      {"run", file, "--out", out_.string(), "--set", "output.figures=false"}, default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double rho = 1.0, resistance = 0.01 * 1e-3 / 2e-5, p0 = 2.0, height = 0.2;
  const double u = (-resistance + std::sqrt(resistance * resistance + 2 * rho * p0)) / rho;
  EXPECT_NEAR(last_row(out_ / "monitors" / "outflow.csv")["q"], u * height, 1e-6 * u * height);
}

// A physical group of the mesh file with no face on the fluid (tests/data/bad/valid/
// square_stray_group.geo: 'spare', two line elements beside the square) makes no patch: `frazil
// check` and `frazil run` say so with its element count, and the case needs no table for it.
TEST_F(FluidRunners, AGroupWithoutFacesOnTheFluidIsAWarningWithItsCount) {
  const std::string file = std::string(FRAZIL_TEST_DATA_DIR) + "/bad/valid/stray_group_case.toml";
  const std::string warning =
      "warning  physical group 'spare' (2 elements) has no face on a fluid cell: it is no patch "
      "and no zone";
  const auto check = run_in_process({"check", file}, default_runners());
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find(warning), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("patches  inlet (2 faces), outlet (2 faces), wall (4 faces)\n"),
            std::string::npos)
      << check.out;
  const auto run = run_in_process(
      {"run", file, "--out", (out_ / "stray").string(), "--set", "fluid.viscosity=0.1", "--set",
       "fluid.density=1.0", "--set", "output.figures=false"},
      default_runners());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(slurp(out_ / "stray" / "log.txt").find(warning), std::string::npos);
}

// The resolved case a run writes (results/case.toml) is a case file: `frazil check` and
// `frazil run` take it as it is, for the fluid and the coupled solver.
TEST_F(FluidRunners, TheWrittenCaseFileChecksAndRuns) {
  const auto r = run("poiseuille", out_ / "a", {"mesh.nx=8", "mesh.ny=4", "output.figures=false"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string written = (out_ / "a" / "case.toml").string();
  const auto check = run_in_process({"check", written}, default_runners());
  EXPECT_EQ(check.exit_code, 0) << check.err << slurp(written);
  const auto again =
      run_in_process({"run", written, "--out", (out_ / "b").string()}, default_runners());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp(out_ / "a" / "series.csv"), slurp(out_ / "b" / "series.csv"));
  const auto coupled =
      run_in_process({"run", kCases + "filter2d/case.toml", "--out", (out_ / "c").string(), "--set",
                      "time.steps=1", "--set", "output.vtk=false", "--set", "output.figures=false"},
                     default_runners());
  ASSERT_EQ(coupled.exit_code, 0) << coupled.err;
  const auto check_coupled =
      run_in_process({"check", (out_ / "c" / "case.toml").string()}, default_runners());
  EXPECT_EQ(check_coupled.exit_code, 0) << check_coupled.err;
}

// A baffle across the whole channel cuts the mesh in two: the set-up says so, with the sizes.
TEST_F(FluidRunners, CheckWarnsOfDisconnectedRegions) {
  std::filesystem::create_directories(out_);
  const fs::path file = out_ / "cut.toml";
  std::string text = slurp(kCases + "poiseuille/case.toml");
  text += "\n[zone.filter]\ntype = \"baffle\"\n";
  { std::ofstream(file) << text; }
  const auto r = run_in_process({"check", file.string(), "--set", "mesh.filter_x=1.0", "--set",
                                 "mesh.nx=8", "--set", "mesh.ny=4"},
                                default_runners());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("warning  the mesh has 2 disconnected regions (cells: 16, 16)"),
            std::string::npos)
      << r.out;
  const auto whole = run_in_process({"check", kCases + "poiseuille/case.toml"}, default_runners());
  EXPECT_EQ(whole.out.find("disconnected"), std::string::npos) << whole.out;
}

TEST_F(FluidRunners, SteadyNotConvergedIsARunFailure) {
  const auto r =
      run("poiseuille", out_, {"mesh.nx=8", "mesh.ny=4", "fluid.max_steady_iterations=2"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("fluid.max_steady_iterations"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace frazil::app
