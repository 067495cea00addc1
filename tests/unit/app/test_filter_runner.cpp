// The filter runner (src/app/runners/filter.cpp) end to end on a tiny channel: one .pvd entry
// per snapshot time (the end of the run is not written twice when it is also a figure time),
// the real call counts in the phase table, the [inlet] pump-curve keys (the flow rate that
// series.csv reports is the inlet's actual flow) and their errors naming the key; the
// coupling.interpolation key reaches the coupling parameters, a bad value names the key and
// the allowed values; the [injection] log-normal radius keys reach the injector; a stalled run
// stops with the coupling.stall_* message and keeps its series; coupling.closure_solid_fraction
// reaches the coupling; particles.added_mass reaches the particles; MLS interpolation of
// order-2 cell averages is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "cli_harness.hpp"
#include "core/series_writer.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using testing::run_in_process;
using testing::slurp;

std::vector<std::string> tiny_run(const fs::path& out, int steps, std::vector<std::string> extra) {
  return testing::tiny_filter_run(out, steps, std::move(extra));
}

std::vector<double> pvd_times(const fs::path& pvd) {
  const std::string text = slurp(pvd);
  std::vector<double> times;
  // Plain string search: std::regex trips GCC 12's -Wmaybe-uninitialized under ASan.
  const std::string key = "timestep=\"";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    at += key.size();
    times.push_back(std::stod(text.substr(at, text.find('"', at) - at)));
  }
  return times;
}

// Column `name` of a CSV file written by SeriesWriter.
std::vector<double> column(const fs::path& csv, const std::string& name) {
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  const auto k =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  EXPECT_LT(k, header.size()) << name << " not in " << line;
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= k && std::getline(row, cell, ','); ++i) {
    }
    values.push_back(std::stod(cell));
  }
  return values;
}

class FilterRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() /
           ("frazil_filter_runner_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(out_);
  }
  void TearDown() override { fs::remove_all(out_); }
  fs::path out_;
};

TEST_F(FilterRunner, EndOfRunIsNotWrittenTwiceWhenItIsAFigureTime) {
  // Snapshots every 3 steps (3, 6 ms) and figure times 2 ms and 6 ms = the end of the run.
  const auto r = run_in_process(tiny_run(out_, 6,
                                         {"output.every_steps=3",
                                          "output.figure_times=[0.002, "
                                          "0.006]"}),
                                default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* pvd : {"fields.pvd", "particles.pvd", "contacts.pvd"}) {
    const std::vector<double> times = pvd_times(out_ / pvd);
    ASSERT_EQ(times.size(), 3u) << pvd << ":\n" << slurp(out_ / pvd);
    EXPECT_NEAR(times[0], 0.002, 1e-9);
    EXPECT_NEAR(times[1], 0.003, 1e-9);
    EXPECT_NEAR(times[2], 0.006, 1e-9);
  }
  // One figure-data file per figure time.
  int data_files = 0;
  for (const auto& e : fs::directory_iterator(out_ / "figures" / "data"))
    data_files += e.is_regular_file();
  EXPECT_EQ(data_files, 2);
}

TEST_F(FilterRunner, PhaseTableShowsTheRealCallCounts) {
  const auto r = run_in_process(tiny_run(out_, 5, {"output.vtk=false", "output.figures=false"}),
                                default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string log = slurp(out_ / "log.txt");
  const std::size_t row = log.find("\nfluid solve ");
  ASSERT_NE(row, std::string::npos) << log;
  std::istringstream summary(log.substr(row + std::string("\nfluid solve ").size()));
  long calls = 0;
  summary >> calls;
  EXPECT_EQ(calls, 5) << log;  // one fluid solve per coupled step
}

TEST_F(FilterRunner, PumpCurveInletReportsTheActualFlowRate) {
  // A pump that can push the initial 0.1 m/s (Q = 1e-3 m^2/s) only against no resistance:
  // the clean channel's pressure drop already lowers the flow below the initial one.
  const auto r =
      run_in_process(tiny_run(out_, 20,
                              {"inlet.kind=\"pump_curve\"", "inlet.pump_dp0=0.5",
                               "inlet.pump_q0=1e-3", "output.vtk=false", "output.figures=false"}),
                     default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto q = column(out_ / "series.csv", "flow_rate");
  const auto u = column(out_ / "series.csv", "inlet_velocity");
  ASSERT_EQ(q.size(), 20u);
  ASSERT_EQ(u.size(), 20u);
  for (std::size_t n = 0; n < q.size(); ++n)
    EXPECT_NEAR(q[n], u[n] * 0.01, 1e-6 * 1e-3) << "step " << n;  // outlet flow = inlet U H
  EXPECT_LT(q.back(), 0.999e-3);                                  // the pump curve lowered the flow
  EXPECT_GT(q.back(), 0.0);
}

TEST_F(FilterRunner, BadPumpCurveKeysNameTheKey) {
  auto r =
      run_in_process(tiny_run(out_, 2,
                              {"inlet.kind=\"pump_curve\"", "inlet.pump_table_q=[0.0, 1e-3, 2e-3]",
                               "inlet.pump_table_dp=[10.0, 12.0, 0.0]"}),
                     default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("inlet.pump_table_dp"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("decreasing"), std::string::npos) << r.err;

  r = run_in_process(tiny_run(out_, 2, {"inlet.kind=\"pump_curve\"", "inlet.pump_dp0=10.0"}),
                     default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pump_q0"), std::string::npos) << r.err;

  r = run_in_process(tiny_run(out_, 2, {"inlet.pump_dp0=10.0"}), default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("inlet.pump_dp0"), std::string::npos) << r.err;

  // Initial flow 0.1 m/s * 0.01 m = 1e-3 m^2/s above the free delivery 5e-4 m^2/s.
  r = run_in_process(
      tiny_run(out_, 2, {"inlet.kind=\"pump_curve\"", "inlet.pump_dp0=10.0", "inlet.pump_q0=5e-4"}),
      default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fluid.inlet_velocity"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("free delivery"), std::string::npos) << r.err;
}

TEST_F(FilterRunner, InterpolationKeyReachesTheCouplingAndBadValuesAreRejected) {
  auto r = run_in_process(tiny_run(out_, 2, {"coupling.interpolation=\"trilinear\""}),
                          default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("coupling.interpolation"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trilinear"), std::string::npos) << r.err;
  for (const char* allowed : {"taylor", "mls", "host_cell"})
    EXPECT_NE(r.err.find(allowed), std::string::npos) << allowed << " not listed in: " << r.err;

  // Default taylor; mls when set (the runner logs the value it put into CouplingParams).
  for (const std::string kind : {"", "mls", "host_cell"}) {
    fs::remove_all(out_);
    std::vector<std::string> extra{"output.vtk=false", "output.figures=false"};
    if (!kind.empty()) extra.push_back("coupling.interpolation=\"" + kind + "\"");
    r = run_in_process(tiny_run(out_, 2, extra), default_runners());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string log = slurp(out_ / "log.txt");
    const std::string expected =
        "by " + (kind.empty() ? std::string("taylor") : kind) + " interpolation";
    EXPECT_NE(log.find(expected), std::string::npos) << expected << " not in:\n" << log;
  }
}

TEST_F(FilterRunner, LogNormalRadiusKeysReachTheInjector) {
  // A median of 1 mm, sigma 0.2 leaves ~2e-12 of the law in [150, 250] um: refused before the
  // run, naming the key.
  auto r = run_in_process(tiny_run(out_, 2,
                                   {"injection.radius_distribution=\"log_normal\"",
                                    "injection.log_normal_median=1e-3"}),
                          default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("injection.log_normal_median"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of its mass in"), std::string::npos) << r.err;
  // 3.8 % of the default law (median 200 um, sigma 0.2) lies in [285, 400] um: below the 5 %
  // the runner asks for, refused too (the rejection sampler fails a draw with probability
  // (1 - q)^1000: ~4e-5 per particle at q = 1 %).
  r = run_in_process(tiny_run(out_, 2,
                              {"injection.radius_distribution=\"log_normal\"",
                               "injection.r_min=285e-6", "injection.r_max=400e-6"}),
                     default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("injection.radius_distribution"), std::string::npos) << r.err;
  // A law that fits the range runs.
  fs::remove_all(out_);
  r = run_in_process(
      tiny_run(out_, 2,
               {"output.vtk=false", "output.figures=false",
                "injection.radius_distribution=\"log_normal\"", "injection.log_normal_median=2e-4",
                "injection.log_normal_sigma=0.1"}),
      default_runners());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The log-normal keys with the uniform law are a mistake, named.
  fs::remove_all(out_);
  r = run_in_process(tiny_run(out_, 2, {"injection.log_normal_sigma=0.3"}), default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("injection.log_normal_sigma"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("radius_distribution"), std::string::npos) << r.err;
  // A bad law names the key and the allowed values.
  r = run_in_process(tiny_run(out_, 2, {"injection.radius_distribution=\"gamma\""}),
                     default_runners());
  EXPECT_EQ(r.exit_code, 2);
  for (const char* part : {"injection.radius_distribution", "uniform", "log_normal"})
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " not in: " << r.err;
}

TEST_F(FilterRunner, StalledRunStopsNamingTheQuantityAndKeepsTheSeries) {
  // One outer iteration per step and a tolerance no step can meet: every step ends SIMPLE at
  // its cap with residuals far above 10 x 1e-12, so the third stalled step stops the run.
  const std::vector<std::string> forced{
      "fluid.algorithm=\"simple\"", "fluid.max_outer_iterations=1", "fluid.outer_tolerance=1e-12",
      "output.vtk=false", "output.figures=false"};
  auto extra = forced;
  extra.push_back("coupling.stall_steps=3");
  auto r = run_in_process(tiny_run(out_, 10, extra), default_runners());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  for (const char* part : {"stalled run stopped at t = 0.003 s", "fluid.max_outer_iterations = 1",
                           "coupling.stall_residual_factor = 10", "coupling.stall_steps = 3",
                           "3 consecutive steps since t = 0.001 s"})
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " not in: " << r.err;
  // series.csv keeps the steps up to the stop, the log says why.
  const auto t = column(out_ / "series.csv", "time");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t.back(), 0.003, 1e-12);
  EXPECT_NE(slurp(out_ / "log.txt").find("stalled run stopped"), std::string::npos);
  // stall_steps = 0 switches the stop off: the same run goes its 10 steps.
  fs::remove_all(out_);
  extra = forced;
  extra.push_back("coupling.stall_steps=0");
  r = run_in_process(tiny_run(out_, 10, extra), default_runners());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(column(out_ / "series.csv", "time").size(), 10u);
}

TEST_F(FilterRunner, ClosureSolidFractionKeyReachesTheCoupling) {
  // auto: mapped in consistent mode, the 2D area fraction in paper mode; area / mapped win over
  // the mode (the runner logs the value it put into CouplingParams::map_2d_to_3d).
  struct Case {
    std::string mode, key, expected;
  };
  for (const Case& c : {Case{"consistent", "", "mapped"}, Case{"paper", "", "2D area"},
                        Case{"paper", "mapped", "mapped"}, Case{"consistent", "area", "2D area"}}) {
    fs::remove_all(out_);
    std::vector<std::string> extra{"output.vtk=false", "output.figures=false",
                                   "coupling.mode=\"" + c.mode + "\""};
    if (!c.key.empty()) extra.push_back("coupling.closure_solid_fraction=\"" + c.key + "\"");
    const auto r = run_in_process(tiny_run(out_, 1, extra), default_runners());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string log = slurp(out_ / "log.txt");
    const std::string want = "closures on the " + c.expected + " solid fraction";
    EXPECT_NE(log.find(want), std::string::npos)
        << c.mode << "/" << c.key << ": " << want << " not in:\n"
        << log;
  }
  const auto r = run_in_process(tiny_run(out_, 1, {"coupling.closure_solid_fraction=\"3d\""}),
                                default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("coupling.closure_solid_fraction"), std::string::npos) << r.err;
}

TEST_F(FilterRunner, AddedMassKeyReachesTheParticles) {
  // A sphere's 0.5 by default, none in paper mode (the paper leaves it out), the key wins over
  // the mode (the runner logs the C_A it put into ParticleSystemConfig).
  struct Case {
    std::string mode, key, expected;
  };
  for (const Case& c : {Case{"consistent", "", "0.5"}, Case{"paper", "", "0"},
                        Case{"paper", "0.25", "0.25"}, Case{"consistent", "0", "0"}}) {
    fs::remove_all(out_);
    std::vector<std::string> extra{"output.vtk=false", "output.figures=false",
                                   "coupling.mode=\"" + c.mode + "\""};
    if (!c.key.empty()) extra.push_back("particles.added_mass=" + c.key);
    const auto r = run_in_process(tiny_run(out_, 1, extra), default_runners());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string log = slurp(out_ / "log.txt");
    const std::string want = "added-mass coefficient " + c.expected + "\n";
    EXPECT_NE(log.find(want), std::string::npos)
        << c.mode << "/" << c.key << ": " << want << " not in:\n"
        << log;
  }
  const auto r = run_in_process(tiny_run(out_, 1, {"particles.added_mass=-1"}), default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("particles.added_mass"), std::string::npos) << r.err;
}

TEST_F(FilterRunner, MlsInterpolationOfCellAveragesIsRefused) {
  // fluid.order = 2 stores cell averages; the anchored MLS interpolation reads centroid values.
  auto r = run_in_process(tiny_run(out_, 1,
                                   {"fluid.order=2", "coupling.interpolation=\"mls\"",
                                    "output.vtk=false", "output.figures=false"}),
                          default_runners());
  EXPECT_EQ(r.exit_code, 2);
  for (const char* part : {"coupling.interpolation", "fluid.order = 2", "cell averages"})
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " not in: " << r.err;
  // Order 2 with the Taylor interpolation, and mls with order 1, still run.
  for (const std::vector<std::string>& ok :
       {std::vector<std::string>{"fluid.order=2", "coupling.interpolation=\"taylor\""},
        std::vector<std::string>{"fluid.order=1", "coupling.interpolation=\"mls\""}}) {
    fs::remove_all(out_);
    auto extra = ok;
    extra.push_back("output.vtk=false");
    extra.push_back("output.figures=false");
    r = run_in_process(tiny_run(out_, 1, extra), default_runners());
    EXPECT_EQ(r.exit_code, 0) << ok[0] << " " << ok[1] << ": " << r.err;
  }
}

}  // namespace
}  // namespace frazil::app
