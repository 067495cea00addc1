// The figures of a small synthetic filter case, redrawn from a results folder (series.csv and
// figure-data snapshots) in PNG and vector form, with non-trivial content; and the snapshot
// file round trip.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "png_probe.hpp"
#include "render/run_figures.hpp"
#include "synthetic_case.hpp"

namespace frazil::render {
namespace {

namespace fs = std::filesystem;

fs::path make_results(const std::string& name) {
  const testing::SyntheticCase c;
  const fs::path dir = testing::output_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "figures" / "data");
  std::ofstream(dir / "series.csv") << c.series_csv(3.0, 0.01);
  for (double t : {0.5, 1.0, 2.0, 3.0}) {
    write_snapshot(dir / "figures" / "data" / snapshot_file_name(t), c.snapshot(t, 80, 20));
  }
  return dir;
}

TEST(FigureData, SnapshotRoundTrip) {
  const testing::SyntheticCase c;
  const Snapshot s = c.snapshot(1.0, 12, 3);
  const fs::path p = testing::output_dir() / snapshot_file_name(1.0);
  write_snapshot(p, s);
  const Snapshot r = read_snapshot(p);
  EXPECT_DOUBLE_EQ(r.time, 1.0);
  ASSERT_EQ(r.mesh.n_cells(), s.mesh.n_cells());
  EXPECT_EQ(r.mesh.vertices, s.mesh.vertices);
  ASSERT_EQ(r.fields.size(), 2u);
  EXPECT_EQ(r.fields[1].name, "velocity_magnitude");
  EXPECT_EQ(r.fields[1].unit, "m/s");
  for (std::size_t i = 0; i < s.fields[1].values.size(); ++i) {
    EXPECT_NEAR(r.fields[1].values[i], s.fields[1].values[i],
                1e-8 * std::abs(s.fields[1].values[i]));
  }
  ASSERT_EQ(r.particles.size(), s.particles.size());
  ASSERT_GT(r.particles.size(), 10u);
  // Written with 9 significant digits.
  EXPECT_NEAR(r.particles.radius[3], s.particles.radius[3], 1e-8 * s.particles.radius[3]);
  ASSERT_EQ(r.contacts.size(), s.contacts.size());
  EXPECT_NEAR(r.contacts.force.back(), s.contacts.force.back(), 1e-8 * s.contacts.force.back());
  EXPECT_LT(snapshot_file_name(0.5), snapshot_file_name(10.0));  // names sort by time
}

TEST(FigureData, MalformedFileNamesLine) {
  const fs::path p = testing::output_dir() / "bad_snapshot.txt";
  std::ofstream(p) << "frazil-figure-data 1\ntime 0.5\npoints 2\n0 0\n1 x\nend\n";
  try {
    read_snapshot(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 5);
    EXPECT_EQ(e.where().column, 3);
  }
}

// Every figure of the case, in the given format.
std::vector<fs::path> redraw(const fs::path& dir, ImageFormat format) {
  RunFigureOptions o;
  o.figure.format = format;
  o.figure.width_px = 900;
  o.case_name = "synthetic";
  return redraw_figures(dir, o);
}

TEST(RunFigures, SmallCaseInPngHasContent) {
  const fs::path dir = make_results("results_png");
  const auto files = redraw(dir, ImageFormat::png);
  // 2 series + 4 times x (2 fields + contacts) + panel.
  EXPECT_EQ(files.size(), 2u + 4u * 3u + 1u);
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_GT(fs::file_size(f), 5000u) << f;
    testing::PngProbe png(f);
    // Not blank: many distinct colours (colour maps, anti-aliased text and lines).
    EXPECT_GT(png.distinct_colours(), 50u) << f;
    // Mostly not background, nor all background.
    std::size_t white = 0;
    for (int y = 0; y < png.height(); y += 2)
      for (int x = 0; x < png.width(); x += 2) white += png.argb(x, y) == 0xffffffffu;
    const double frac = static_cast<double>(white) / ((png.width() / 2) * (png.height() / 2));
    EXPECT_GT(frac, 0.05) << f;
    EXPECT_LT(frac, 0.98) << f;
  }
  EXPECT_TRUE(fs::exists(dir / "figures" / "solid_fraction_t3.000.png"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "fields_panel.png"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "pressure_drop.png.tmp"));
}

TEST(RunFigures, SmallCaseInSvgAndPdf) {
  const fs::path dir = make_results("results_vector");
  for (ImageFormat f : {ImageFormat::svg, ImageFormat::pdf}) {
    const auto files = redraw(dir, f);
    EXPECT_EQ(files.size(), 2u + 4u * 3u + 1u);
    for (const auto& p : files) {
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_EQ(p.extension().string(), std::string(".") + extension(f));
      EXPECT_GT(fs::file_size(p), 10000u) << p;
      std::ifstream in(p, std::ios::binary);
      std::string head(5, '\0');
      in.read(head.data(), 5);
      if (f == ImageFormat::pdf) {
        EXPECT_EQ(head, "%PDF-") << p;
      } else {
        EXPECT_EQ(head, "<?xml") << p;
      }
    }
  }
}

TEST(RunFigures, VectorPageIsWidthOverDpiInches) {
  // 900 x 540 px at 150 dpi: a page of 6 x 3.6 in = 432 x 259.2 pt.
  const fs::path dir = make_results("results_page");
  RunFigureOptions o;
  o.figure.width_px = 900;
  o.maps = o.contacts = o.panel = false;
  for (ImageFormat f : {ImageFormat::svg, ImageFormat::pdf}) {
    o.figure.format = f;
    redraw_figures(dir, o);
    const fs::path p = dir / "figures" / (std::string("pressure_drop.") + extension(f));
    std::ifstream in(p, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (f == ImageFormat::svg) {
      EXPECT_NE(text.find("width=\"432pt\" height=\"259.2pt\""), std::string::npos);
    } else {
      EXPECT_NE(text.find("/MediaBox [ 0 0 432 259.2 ]"), std::string::npos);
    }
  }
}

TEST(RunFigures, EmptyFolderIsAnInputError) {
  const fs::path dir = testing::output_dir() / "results_empty";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_THROW(redraw_figures(dir), InputError);
  EXPECT_THROW(redraw_figures(dir / "missing"), InputError);
}

}  // namespace
}  // namespace frazil::render
