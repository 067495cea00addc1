// The parts of `frazil report` (app/report/): size classes count and weigh each captured
// particle; on a short real run the captured ice agrees with the run's own deposit count and with
// the particles file read independently, and both pages are written (the HTML one with every
// figure inlined); a valve's opening time and the flow split come from its monitor; the resolved
// case is read back with its defaults. The page in a real browser: tests/regression/app.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "app/report/clogging_report.hpp"
#include "app/report/resolved_case.hpp"
#include "cli_harness.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtk_reader.hpp"
#include "render/csv_table.hpp"
#include "short_filter_run.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;

double sphere_ice(double r) {
  return 917.0 * 0.5 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

TEST(ReportSizeClasses, CountAndWeighEachCapturedParticle) {
  const std::vector<double> r = {150e-6, 160e-6, 199e-6, 201e-6, 250e-6, 260e-6, 140e-6, 175e-6};
  const std::vector<double> state = {1, 1, 1, 1, 1, 1, 1, 0};  // the last one is in flight
  const std::vector<SizeClass> k = size_classes(r, state, 150e-6, 250e-6, 2, 917.0, 0.5);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_DOUBLE_EQ(k[0].r_lo, 150e-6);
  EXPECT_DOUBLE_EQ(k[1].r_hi, 250e-6);
  // [150, 200): 150, 160, 199 and 140 (below the range); [200, 250]: 201, 250 and 260 (above).
  EXPECT_EQ(k[0].count, 4);
  EXPECT_EQ(k[1].count, 3);
  EXPECT_NEAR(k[0].mass,
              sphere_ice(150e-6) + sphere_ice(160e-6) + sphere_ice(199e-6) + sphere_ice(140e-6),
              1e-20);
  EXPECT_NEAR(k[1].mass, sphere_ice(201e-6) + sphere_ice(250e-6) + sphere_ice(260e-6), 1e-20);
}

TEST(ReportResolvedCase, ReadsSetKeysDefaultsAndTables) {
  const ResolvedCase c = parse_resolved_case(
      "# Resolved case\n[case]\nname = \"pipe # 1\"\n[output]\nfigure_times = [0.5, 1.0]  # s\n"
      "# every_steps = 10  # default\n# [inlet]\n# kind = \"fixed\"  # default\n"
      "[injector.ice]\ntype = \"patch\"\n# porosity = 0.5  # -, default\n");
  EXPECT_EQ(c.text("case", "name"), "pipe # 1");
  EXPECT_EQ(c.numbers("output", "figure_times"), std::vector<double>({0.5, 1.0}));
  EXPECT_EQ(c.find("output")->keys[0].unit, "s");
  EXPECT_EQ(c.text("output", "every_steps"), "10");
  EXPECT_TRUE(c.find("output")->keys[1].is_default);
  EXPECT_EQ(c.text("inlet", "kind"), "fixed");  // a section of defaults only
  ASSERT_EQ(c.family("injector").size(), 1u);
  EXPECT_EQ(c.text("injector.ice", "porosity"), "0.5");
  EXPECT_EQ(c.text("output", "kind", "none"), "none");
}

TEST(ReportOnARealRun, CapturedIceAgreesWithTheRunAndThePagesAreWritten) {
  const fs::path results =
      fs::temp_directory_path() / ("frazil_report_unit_" + std::to_string(::getpid()));
  const testing::CliResult run = testing::short_filter_run(results);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CloggingReport r = gather_clogging_report(results);
  ASSERT_TRUE(r.ice);
  // The run's own count of the deposit (series.csv, its deposit monitor) at the last step,
  // which is the last particles file.
  const render::CsvTable series = render::CsvTable::read(results / "series.csv");
  EXPECT_EQ(r.ice->captured, static_cast<long>(series.column("captured").back()));
  EXPECT_GT(r.ice->captured, 10);
  // The captured mass from the particles file, read here on its own.
  const auto entries = io::read_pvd(results / "particles.pvd");
  const io::VtkDataSet cloud = io::read_vtk_xml(entries.back().file);
  double mass = 0.0;
  long n = 0;
  for (std::size_t p = 0; p < cloud.points.size(); ++p) {
    if (cloud.find_point_array("state")->values[p] != 1.0) continue;
    mass += sphere_ice(cloud.find_point_array("radius")->values[p]);
    ++n;
  }
  EXPECT_EQ(n, r.ice->captured);
  double sum = 0.0;
  long count = 0;
  for (const SizeClass& k : r.ice->classes) {
    sum += k.mass;
    count += k.count;
  }
  EXPECT_NEAR(sum, mass, 1e-12 * mass);
  EXPECT_NEAR(r.ice->mass, mass, 1e-12 * mass);
  EXPECT_EQ(count, n);
  // The case's radii [150, 250] µm in 5 classes of 20 µm.
  ASSERT_EQ(r.ice->classes.size(), 5u);
  EXPECT_DOUBLE_EQ(r.ice->classes.front().r_lo, 150e-6);
  EXPECT_DOUBLE_EQ(r.ice->classes.back().r_hi, 250e-6);
  ASSERT_TRUE(r.pressure_drop && r.flow_rate);
  EXPECT_EQ(r.pressure_drop->y.back(), series.column("pressure_drop").back());
  EXPECT_EQ(r.flow_rate->unit, "m²/s");
  ASSERT_EQ(r.deposits.size(), 1u);
  EXPECT_EQ(*r.deposits[0].thickness, series.column("deposit_thickness").back());
  EXPECT_EQ(*r.deposits[0].fuel_fraction, series.column("deposit_fuel_fraction").back());
  EXPECT_TRUE(r.valves.empty());

  const testing::CliResult report =
      testing::run_in_process({"report", results.string(), "--width", "500"}, default_runners());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string md = testing::slurp(results / "report.md");
  const std::string html = testing::slurp(results / "report.html");
  for (const char* figure :
       {"report/pressure_drop.png", "report/flow_rate.png", "report/fields_panel.png"}) {
    EXPECT_NE(md.find(std::string("](") + figure + ")"), std::string::npos) << figure;
    EXPECT_TRUE(fs::exists(results / figure)) << figure;
  }
  EXPECT_NE(md.find("No valve"), std::string::npos);
  EXPECT_NE(md.find("| all | " + std::to_string(n) + " |"), std::string::npos) << md;
  // Self-contained: every image is a data URI, nothing else is loaded.
  EXPECT_EQ(html.find("src=\"report/"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  std::size_t images = 0;
  for (std::size_t at = html.find("<img"); at != std::string::npos;
       at = html.find("<img", at + 1)) {
    ++images;
    EXPECT_EQ(html.compare(html.find("src=\"", at), 27, "src=\"data:image/png;base64,"), 0);
  }
  EXPECT_EQ(images, 4u);  // Δp, Q, the contact network and the field panel at the end
  fs::remove_all(results);
}

TEST(ReportValve, OpeningTimeAndFlowSplitFromTheMonitors) {
  const fs::path results =
      fs::temp_directory_path() / ("frazil_report_valve_" + std::to_string(::getpid()));
  fs::remove_all(results);
  fs::create_directories(results / "monitors");
  std::ofstream(results / "monitors" / "bypass.csv")
      << "time,open,pressure_difference,flow_rate\n0.1,0,50,0\n0.2,0,90,0\n0.3,1,120,0.4\n"
         "0.4,1,110,0.5\n";
  std::ofstream(results / "monitors" / "spare.csv")
      << "time,open,pressure_difference,flow_rate\n0.1,0,5,0\n0.4,0,9,0\n";
  std::ofstream(results / "monitors" / "flow.csv") << "time,q\n0.1,1.0\n0.4,2.0\n";
  std::ofstream(results / "monitors" / "dp.csv") << "time,dp\n0.1,10\n0.4,130\n";
  const CloggingReport r = gather_clogging_report(results);
  ASSERT_EQ(r.valves.size(), 2u);
  EXPECT_EQ(r.valves[0].name, "bypass");
  ASSERT_TRUE(r.valves[0].opened_at);
  EXPECT_EQ(*r.valves[0].opened_at, 0.3);
  EXPECT_TRUE(r.valves[0].open_at_end);
  EXPECT_EQ(r.valves[0].valve_flow, 0.5);
  EXPECT_EQ(*r.valves[0].filter_flow, 1.5);
  EXPECT_FALSE(r.valves[1].opened_at);
  ASSERT_TRUE(r.pressure_drop);
  EXPECT_EQ(r.pressure_drop->source, "monitors/dp.csv");
  const testing::CliResult report =
      testing::run_in_process({"report", results.string(), "--width", "400"}, default_runners());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string md = testing::slurp(results / "report.md");
  EXPECT_NE(md.find("| bypass | opened at t = 0.3 s | open | 1.5 (75.0 %) | 0.5 (25.0 %) | 2 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| spare | did not open | shut |"), std::string::npos) << md;
  EXPECT_NE(md.find("No particles"), std::string::npos) << md;
  EXPECT_NE(md.find("No passage monitor"), std::string::npos) << md;
  fs::remove_all(results);
}

// A valve that opens, re-seats and opens again, the ice through it by size class (a passage
// monitor on the valve zone, named so in case.toml) and the deposit's mass by size class.
TEST(ReportValve, EveryOpeningTheFlowSplitOverTimeAndTheIceThroughTheBypass) {
  const fs::path results =
      fs::temp_directory_path() / ("frazil_report_bypass_" + std::to_string(::getpid()));
  fs::remove_all(results);
  fs::create_directories(results / "monitors");
  std::ofstream(results / "case.toml")
      << "[case]\nname = \"bypass\"\nsolver = \"coupled\"\n\n[zone.valve]\ntype = "
         "\"valve\"\n\n[zone.screen]\ntype = \"filter\"\n\n[monitor.through]\ntype = "
         "\"passage\"\nzone = \"valve\"\n\n[monitor.sieve]\ntype = \"passage\"\nzone = "
         "\"screen\"\n";
  std::ofstream(results / "monitors" / "bypass.csv")
      << "time,open,pressure_difference,flow_rate\n0.1,0,50,0\n0.2,1,120,0.4\n0.3,0,20,0\n"
         "0.4,1,110,0.5\n";
  // The total flow at 0.1 and 0.3 only: interpolated at 0.2, unknown at 0.4.
  std::ofstream(results / "monitors" / "flow.csv") << "time,q\n0.1,1.0\n0.3,2.0\n";
  std::ofstream(results / "monitors" / "through.csv")
      << "time,passed,returned,passed_mass,returned_mass,passed_r100_200um,passed_r200_300um,"
         "passed_mass_r100_200um,passed_mass_r200_300um\n0.1,0,0,0,0,0,0,0,0\n"
         "0.4,7,1,0.004,0.001,3,4,0.001,0.003\n";
  std::ofstream(results / "monitors" / "sieve.csv")
      << "time,passed,returned,passed_mass,returned_mass\n0.4,2,0,0.0005,0\n";
  std::ofstream(results / "monitors" / "cake.csv")
      << "time,captured,captured_mass,thickness_mean,thickness_max,covered_fraction,"
         "solid_fraction,fuel_fraction,pressure_difference,zone_force,captured_r100_200um,"
         "captured_r200_300um,captured_mass_r100_200um,captured_mass_r200_300um\n"
         "0.4,10,0.02,0.001,0.002,0.5,0.4,0.8,100,0.1,6,4,0.005,0.015\n";
  const CloggingReport r = gather_clogging_report(results);
  ASSERT_EQ(r.valves.size(), 1u);
  const ValveReport& v = r.valves[0];
  ASSERT_EQ(v.events.size(), 3u);
  EXPECT_EQ(v.events[0].time, 0.2);
  EXPECT_TRUE(v.events[0].opened);
  EXPECT_EQ(v.events[1].time, 0.3);
  EXPECT_FALSE(v.events[1].opened);
  EXPECT_EQ(v.events[2].time, 0.4);
  ASSERT_EQ(v.total_q.size(), 4u);
  EXPECT_DOUBLE_EQ(v.total_q[1], 1.5);
  EXPECT_TRUE(std::isnan(v.total_q[3]));
  ASSERT_EQ(r.passages.size(), 2u);
  const PassageReport& p = r.passages[1];  // monitors in file name order: sieve, through
  EXPECT_EQ(p.name, "through");
  EXPECT_EQ(p.zone, "valve");
  EXPECT_TRUE(p.valve);
  EXPECT_FALSE(r.passages[0].valve);
  EXPECT_EQ(p.passed, 7);
  ASSERT_EQ(p.classes.size(), 2u);
  EXPECT_DOUBLE_EQ(p.classes[1].r_lo, 200e-6);
  EXPECT_EQ(p.classes[1].count, 4);
  EXPECT_EQ(p.classes[1].mass, 0.003);
  ASSERT_EQ(r.deposits.size(), 1u);
  ASSERT_EQ(r.deposits[0].classes.size(), 2u);
  EXPECT_EQ(r.deposits[0].classes[0].count, 6);

  const testing::CliResult report =
      testing::run_in_process({"report", results.string(), "--width", "400"}, default_runners());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string md = testing::slurp(results / "report.md");
  EXPECT_NE(md.find("| bypass | opened | 0.2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| bypass | re-seated | 0.3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| through | valve (valve: the by-pass) | 7 | 0.004 | 1 | 0.001 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| through | 200.0 – 300.0 | 4 | 0.003 | 75.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| monitor cake | 200.0 – 300.0 | 4 | 0.015 | 75.0 |"), std::string::npos)
      << md;
  EXPECT_TRUE(fs::exists(results / "report" / "flow_split_bypass.png"));
  EXPECT_NE(md.find("report/flow_split_bypass.png"), std::string::npos) << md;
  fs::remove_all(results);
}

TEST(ReportCommand, MissingOrEmptyFolderIsAnInputError) {
  EXPECT_EQ(
      testing::run_in_process({"report", "/nonexistent/results"}, default_runners()).exit_code, 2);
  const fs::path empty =
      fs::temp_directory_path() / ("frazil_report_empty_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  const testing::CliResult r =
      testing::run_in_process({"report", empty.string()}, default_runners());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nothing to report"), std::string::npos) << r.err;
  fs::remove_all(empty);
}

}  // namespace
}  // namespace frazil::app
