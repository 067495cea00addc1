// The [filter] medium keys of the filter case (src/app/schema/filter.cpp, runners/filter.cpp;
// the porous jump itself is src/fluid/porous_jump.hpp, verified in
// tests/verification/fluid/test_porous_jump.cpp). A clean run (1 ppm, 10 ms: no particle
// reaches the filter) of the tiny channel, 2 cm x 1 cm, with a medium of K = 1e-11 m^2, t = 1 mm in
// jet fuel (mu = 1e-3 Pa s) at U = 0.1 m/s: the Darcy jump is mu t U/K = 1e4 Pa. Gates (analytic):
// the jump across the filter faces equals it to 1 %, and the inlet-outlet pressure drop exceeds the
// same run without the medium by it to 1 % (R H/mu = 1e5: the flattening of the profile at the
// medium costs O(mu U/H) = 0.01 Pa and O(rho U^2) = 8.5 Pa, both <= 0.1 % of the jump). Bad keys
// are rejected with errors naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cli_harness.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using testing::run_in_process;
using testing::slurp;

constexpr double kMu = 1e-3, kU = 0.1, kK = 1e-11, kT = 1e-3;

// The tiny filter case in jet fuel at U = 0.1 m/s with 1 ppm of particles (a clean run).
std::vector<std::string> clean_run(const fs::path& out, int steps, std::vector<std::string> extra) {
  std::vector<std::string> sets{"fluid.viscosity=1e-3", "fluid.inlet_velocity=0.1",
                                "injection.concentration_ppm=1", "output.vtk=false",
                                "output.figures=false"};
  for (auto& e : extra) sets.push_back(std::move(e));
  return testing::tiny_filter_run(out, steps, std::move(sets));
}

// Last value of column `name` of series.csv.
double last_value(const fs::path& csv, const std::string& name) {
  std::istringstream in(slurp(csv));
  std::string line, last;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  const auto k =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  EXPECT_LT(k, header.size()) << name << " not in " << line;
  while (std::getline(in, line)) last = line;
  std::stringstream row(last);
  std::string cell;
  for (std::size_t i = 0; i <= k && std::getline(row, cell, ','); ++i) {
  }
  return std::stod(cell);
}

class FilterMedium : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() /
           ("frazil_filter_medium_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(out_);
  }
  void TearDown() override {
    fs::remove_all(out_);
    fs::remove_all(out_.string() + "_ideal");
  }
  fs::path out_;
};

TEST_F(FilterMedium, CleanRunPressureDropIsTheMediumDarcyJump) {
  const double jump = kMu * kT * kU / kK;  // 1e4 Pa
  auto r = run_in_process(
      clean_run(out_, 10, {"filter.medium_permeability=1e-11", "filter.medium_thickness=1e-3"}),
      default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path ideal = out_.string() + "_ideal";
  r = run_in_process(clean_run(ideal, 10, {}), default_runners());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double dp = last_value(out_ / "series.csv", "pressure_drop");
  const double dp_zone = last_value(out_ / "series.csv", "pressure_drop_filter_faces");
  const double dp_ideal = last_value(ideal / "series.csv", "pressure_drop");
  std::printf("medium: dp %.6g, across the filter faces %.6g, ideal filter dp %.6g, jump %.6g\n",
              dp, dp_zone, dp_ideal, jump);
  EXPECT_NEAR(dp_zone, jump, 0.01 * jump);
  EXPECT_NEAR(dp - dp_ideal, jump, 0.01 * jump);
  EXPECT_LT(std::abs(last_value(ideal / "series.csv", "pressure_drop_filter_faces")),
            0.01 * jump);  // the ideal filter is transparent to the fluid
}

TEST_F(FilterMedium, BadKeysNameTheKey) {
  auto r = run_in_process(
      clean_run(out_, 1, {"filter.medium_permeability=-1e-11", "filter.medium_thickness=1e-3"}),
      default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("filter.medium_permeability"), std::string::npos) << r.err;

  r = run_in_process(clean_run(out_, 1, {"filter.medium_permeability=1e-11"}), default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("filter.medium_thickness"), std::string::npos) << r.err;

  r = run_in_process(
      clean_run(out_, 1, {"filter.medium_thickness=0.0", "filter.medium_permeability=1e-11"}),
      default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("filter.medium_thickness"), std::string::npos) << r.err;

  r = run_in_process(clean_run(out_, 1, {"filter.medium_inertial_resistance=10.0"}),
                     default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("filter.medium_inertial_resistance"), std::string::npos) << r.err;

  r = run_in_process(clean_run(out_, 1,
                               {"filter.medium_permeability=1e-11", "filter.medium_thickness=1e-3",
                                "fluid.order=2"}),
                     default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fluid.order"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace frazil::app
