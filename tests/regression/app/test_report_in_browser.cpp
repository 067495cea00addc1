// `frazil report` read as a reader reads it: the report of a short real run
// (tests/unit/app/short_filter_run.hpp) opened in Debian's headless Chromium, which dumps the
// page's DOM after it has loaded and takes a screenshot. The tables are there with their rows,
// every <img> was decoded by the browser to the size of the PNG the page carries, and each
// figure's region of the screenshot is drawn (not blank), with colour where the figure has it.
//
// The page is probed through a copy with a script appended that writes each image's decoded size
// and place into the DOM (the report itself has no script). Needs /usr/bin/chromium
// (scripts/install-deps.sh); skipped without it. Runs as root: --no-sandbox.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/base64.hpp"
#include "unit/app/cli_harness.hpp"
#include "unit/app/short_filter_run.hpp"
#include "unit/render/png_probe.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;

const char* kChromium = "/usr/bin/chromium";
constexpr int kWidth = 1200, kHeight = 6000;

// Width and height of a PNG from its IHDR chunk (bytes 16..23, big-endian).
std::pair<int, int> png_size(const std::vector<std::byte>& png) {
  if (png.size() < 24) return {0, 0};
  const auto be32 = [&](std::size_t at) {
    return (std::to_integer<int>(png[at]) << 24) | (std::to_integer<int>(png[at + 1]) << 16) |
           (std::to_integer<int>(png[at + 2]) << 8) | std::to_integer<int>(png[at + 3]);
  };
  return {be32(16), be32(20)};
}

struct Probe {
  int natural_w, natural_h, left, top, w, h;
};

TEST(ReportInBrowser, TablesAndFiguresAreThere) {
  if (::access(kChromium, X_OK) != 0) GTEST_SKIP() << kChromium << " is not installed";
  const fs::path dir =
      fs::temp_directory_path() / ("frazil_report_browser_" + std::to_string(::getpid()));
  const fs::path results = dir / "results";
  const testing::CliResult run = testing::short_filter_run(results);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const testing::CliResult report =
      testing::run_in_process({"report", results.string(), "--width", "900"}, default_runners());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string html = testing::slurp(results / "report.html");

  // The PNGs the page carries, decoded here.
  // (std::regex recurses per character: it would overflow the stack on these long strings.)
  std::vector<std::pair<int, int>> carried;
  const std::string prefix = "src=\"data:image/png;base64,";
  for (std::size_t at = html.find(prefix); at != std::string::npos;
       at = html.find(prefix, at + 1)) {
    const std::size_t begin = at + prefix.size();
    const auto bytes = io::base64_decode(html.substr(begin, html.find('"', begin) - begin));
    ASSERT_TRUE(bytes.has_value());
    carried.push_back(png_size(*bytes));
  }
  ASSERT_EQ(carried.size(), 4u);

  const fs::path probe = dir / "probe.html";
  std::ofstream(probe) << html
                       << "<script>window.addEventListener('load', () => {"
                          "for (const img of document.images) {"
                          "const r = img.getBoundingClientRect();"
                          "img.setAttribute('data-probe', [img.naturalWidth, img.naturalHeight,"
                          " Math.round(r.left), Math.round(r.top + window.scrollY),"
                          " Math.round(r.width), Math.round(r.height)].join(' '));}"
                          "document.body.setAttribute('data-probed', document.images.length);"
                          "});</script>\n";
  const fs::path shot = dir / "screenshot.png", dom = dir / "dom.html";
  const std::string command =
      std::string(kChromium) +
      " --headless --no-sandbox --disable-gpu --hide-scrollbars --force-device-scale-factor=1"
      " --window-size=" +
      std::to_string(kWidth) + "," + std::to_string(kHeight) +
      " --screenshot=" + testing::shell_quote(shot.string()) + " --dump-dom " +
      testing::shell_quote("file://" + probe.string()) + " > " +
      testing::shell_quote(dom.string()) + " 2> " + testing::shell_quote((dir / "err").string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << "\n"
                                                             << testing::slurp(dir / "err");
  const std::string page = testing::slurp(dom);
  ASSERT_NE(page.find("data-probed=\"4\""), std::string::npos) << "the load script did not run";

  // Tables, as the browser parsed them.
  for (const char* id : {"case", "flow", "size_classes", "deposit"}) {
    EXPECT_NE(page.find(std::string("<table id=\"") + id + "\">"), std::string::npos) << id;
  }
  const std::size_t classes = page.find("<table id=\"size_classes\">");
  const std::string class_table = page.substr(classes, page.find("</table>", classes) - classes);
  std::size_t rows = 0;
  for (std::size_t at = class_table.find("<tr>"); at != std::string::npos;
       at = class_table.find("<tr>", at + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 7u);  // the header, 5 classes, all

  // Every image decoded by the browser to its PNG's size, and drawn in the screenshot.
  std::vector<Probe> probes;
  const std::string attr = "data-probe=\"";
  for (std::size_t at = page.find(attr); at != std::string::npos; at = page.find(attr, at + 1)) {
    std::istringstream values(page.substr(at + attr.size(), 64));
    Probe p{};
    values >> p.natural_w >> p.natural_h >> p.left >> p.top >> p.w >> p.h;
    ASSERT_TRUE(values) << page.substr(at, 80);
    probes.push_back(p);
  }
  ASSERT_EQ(probes.size(), carried.size());
  render::testing::PngProbe png(shot);
  ASSERT_EQ(png.width(), kWidth);
  for (std::size_t k = 0; k < probes.size(); ++k) {
    SCOPED_TRACE("image " + std::to_string(k));
    const Probe& p = probes[k];
    EXPECT_EQ(p.natural_w, carried[k].first);
    EXPECT_EQ(p.natural_h, carried[k].second);
    ASSERT_GT(p.w, 100);
    ASSERT_GT(p.h, 100);
    ASSERT_LE(p.top + p.h, png.height()) << "the page is taller than the screenshot";
    // Pixels of the region that are not the white background, and those with colour (the
    // series lines, the particles, the colour maps; text and frames are grey).
    long inked = 0, coloured = 0, total = 0;
    for (int y = p.top + 2; y < p.top + p.h - 2; y += 2) {
      for (int x = p.left + 2; x < p.left + p.w - 2; x += 2) {
        const render::Rgb c = png.rgb(x, y);
        const double hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
        inked += lo < 0.9;
        coloured += hi - lo > 0.15;
        ++total;
      }
    }
    EXPECT_GT(inked, total / 100) << "the figure's region is blank";
    EXPECT_GT(coloured, total / 1000) << "the figure's region has no colour";
  }
  // The field panel (the last figure) is mostly colour map.
  const Probe& panel = probes.back();
  long coloured = 0, total = 0;
  for (int y = panel.top + panel.h / 4; y < panel.top + 3 * panel.h / 4; y += 3) {
    for (int x = panel.left + panel.w / 10; x < panel.left + panel.w / 2; x += 3) {
      const render::Rgb c = png.rgb(x, y);
      coloured += std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) > 0.15;
      ++total;
    }
  }
  EXPECT_GT(coloured, total / 3);
  // A strip to the right of the figures is background.
  for (int y = 0; y < png.height(); y += 50) {
    EXPECT_GT(
        std::min({png.rgb(kWidth - 5, y).r, png.rgb(kWidth - 5, y).g, png.rgb(kWidth - 5, y).b}),
        0.95)
        << "row " << y;
  }
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace frazil::app
