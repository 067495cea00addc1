// Logarithmic y axes (log_axis.hpp, Axes with AxisScale::log10, SeriesPlot::y_log): decades
// evenly spaced in pixels, decade ticks and labels for known ranges, and a line drawn on a log
// axis read back from its PNG, broken where the data are not positive.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "png_probe.hpp"
#include "render/log_axis.hpp"
#include "render/series_plot.hpp"

namespace frazil::render {
namespace {

using testing::line_coverage;
using testing::line_row;
using testing::PngProbe;

TEST(LogAxis, DefaultRangeIsWidenedToWholeDecades) {
  const Range a = decade_range({3.0, 8000.0});
  EXPECT_DOUBLE_EQ(a.lo, 1.0);
  EXPECT_DOUBLE_EQ(a.hi, 1e4);
  const Range b = decade_range({0.05, 20.0});
  EXPECT_DOUBLE_EQ(b.lo, 0.01);
  EXPECT_DOUBLE_EQ(b.hi, 100.0);
  const Range c = decade_range({10.0, 1000.0});  // already whole decades: unchanged
  EXPECT_DOUBLE_EQ(c.lo, 10.0);
  EXPECT_DOUBLE_EQ(c.hi, 1000.0);
  const Range d = decade_range({100.0, 100.0});  // one value on a decade: a decade either side
  EXPECT_DOUBLE_EQ(d.lo, 10.0);
  EXPECT_DOUBLE_EQ(d.hi, 1000.0);
  EXPECT_THROW(decade_range({0.0, 5.0}), InputError);
  EXPECT_THROW(decade_range({-1.0, 5.0}), InputError);
  EXPECT_THROW(decade_range({NAN, 5.0}), InputError);
}

TEST(LogAxis, DecadesLabelledAsPowersOfTenOverManyDecades) {
  // The consistent-mode pressure drop, 3 Pa to 8 kPa: 1, 10, ..., 10^4.
  const LogTicks t = log_ticks(decade_range({3.0, 8000.0}));
  ASSERT_EQ(t.major.size(), 5u);
  for (int k = 0; k <= 4; ++k) EXPECT_DOUBLE_EQ(t.major[k], std::pow(10.0, k));
  const std::vector<std::string> labels{"10⁰", "10¹", "10²", "10³", "10⁴"};
  EXPECT_EQ(t.labels, labels);
  // Minor ticks 2..9 x 10^k in each of the four decades.
  ASSERT_EQ(t.minor.size(), 32u);
  EXPECT_DOUBLE_EQ(t.minor.front(), 2.0);
  EXPECT_DOUBLE_EQ(t.minor[8], 20.0);
  EXPECT_DOUBLE_EQ(t.minor.back(), 9000.0);
}

TEST(LogAxis, FewDecadesNearOneArePlainNumbers) {
  const LogTicks t = log_ticks({0.01, 100.0});
  const std::vector<std::string> labels{"0.01", "0.1", "1", "10", "100"};
  EXPECT_EQ(t.labels, labels);
  EXPECT_FALSE(decade_labels_are_powers(t.major));
  EXPECT_TRUE(decade_labels_are_powers({1.0, 1e4}));
  EXPECT_TRUE(decade_labels_are_powers({1e-3, 1.0}));
  EXPECT_EQ(log_tick_label(5e6, true), "5×10⁶");
  EXPECT_EQ(log_tick_label(0.05, false), "0.05");
}

TEST(LogAxis, ManyDecadesLabelEveryFewDecades) {
  // 10^-6 .. 10^9: 16 decades, at most 6 labels: every fifth decade (1-2-5 step of exponents).
  const LogTicks t = log_ticks({1e-6, 1e9}, 6);
  ASSERT_EQ(t.major.size(), 3u);
  EXPECT_DOUBLE_EQ(t.major[0], 1e-5);
  EXPECT_DOUBLE_EQ(t.major[1], 1.0);
  EXPECT_DOUBLE_EQ(t.major[2], 1e5);
  const std::vector<std::string> labels{"10⁻⁵", "10⁰", "10⁵"};
  EXPECT_EQ(t.labels, labels);
  EXPECT_EQ(t.minor.size(), 13u);  // the other decades, unlabelled
  // 10^-1 .. 10^7: 9 decades, every second one.
  const LogTicks u = log_ticks({0.1, 1e7}, 6);
  ASSERT_EQ(u.major.size(), 4u);
  EXPECT_DOUBLE_EQ(u.major.front(), 1.0);
  EXPECT_DOUBLE_EQ(u.major.back(), 1e6);
}

TEST(LogAxis, RangeWithinADecadeIsLabelledAtOneTwoFive) {
  const LogTicks t = log_ticks({2.0, 80.0});  // only one decade (10) inside
  const std::vector<double> major{2.0, 5.0, 10.0, 20.0, 50.0};
  EXPECT_EQ(t.major, major);
  const std::vector<std::string> labels{"2", "5", "10", "20", "50"};
  EXPECT_EQ(t.labels, labels);
  // Narrower than 1-2-5: the linear ticks.
  const LogTicks u = log_ticks({3.0, 4.0});
  ASSERT_GE(u.major.size(), 2u);
  EXPECT_DOUBLE_EQ(u.major.front(), 3.0);
  EXPECT_DOUBLE_EQ(u.major.back(), 4.0);
  EXPECT_EQ(u.labels.size(), u.major.size());
}

TEST(LogAxis, DecadesAreEvenlySpacedInPixels) {
  const PixelRect frame{10.0, 20.0, 400.0, 300.0};
  const Axes ax(frame, {0.0, 1.0}, {1.0, 1e4}, AxisScale::log10);
  ASSERT_TRUE(ax.y_log());
  EXPECT_DOUBLE_EQ(ax.scale_y(), 75.0);  // 300 px over 4 decades
  const std::vector<double> ticks = log_ticks(ax.y_range()).major;
  ASSERT_EQ(ticks.size(), 5u);
  for (int k = 0; k <= 4; ++k) {
    // 10^k on the k-th decade tick, k quarters of the frame up from its bottom.
    EXPECT_NEAR(ax.py(std::pow(10.0, k)), 320.0 - 75.0 * k, 1e-9) << "k = " << k;
    EXPECT_NEAR(ax.py(ticks[k]), 320.0 - 75.0 * k, 1e-9) << "k = " << k;
    EXPECT_NEAR(ax.data_y(320.0 - 75.0 * k), std::pow(10.0, k), 1e-9 * std::pow(10.0, k));
  }
  for (int k = 0; k < 4; ++k) {
    // 10^(k + 1/2) half-way between the two decade ticks (not at 5.5 x 10^k as on a linear axis).
    EXPECT_NEAR(ax.py(std::pow(10.0, k + 0.5)), 0.5 * (ax.py(ticks[k]) + ax.py(ticks[k + 1])),
                1e-9);
  }
  EXPECT_FALSE(std::isfinite(ax.py(0.0)));
  EXPECT_FALSE(std::isfinite(ax.py(-3.0)));
  EXPECT_THROW(Axes(frame, {0.0, 1.0}, {0.0, 10.0}, AxisScale::log10), InputError);
  EXPECT_THROW(Axes(frame, {0.0, 1.0}, {-1.0, 10.0}, AxisScale::log10), InputError);
}

// y = 10^(a t) for t in [0, 3] (a straight line on a log axis), with y replaced by `hole` for
// t strictly inside (t0, t1).
Series exponential(double a, double t0, double t1, double hole) {
  Series s;
  s.label = "10^t";
  s.colour = rgb8(31, 119, 180);
  for (int i = 0; i <= 300; ++i) {
    const double t = 0.01 * i;
    s.x.push_back(t);
    s.y.push_back(t > t0 && t < t1 ? hole : std::pow(10.0, a * t));
  }
  return s;
}

SeriesPlot log_plot(const Series& s) {
  SeriesPlot plot;
  plot.title = "Log axis";
  plot.y_label = "Δp";
  plot.y_unit = "Pa";
  plot.grid = false;  // grid lines would blend with the line
  plot.y_log = true;
  plot.legend_corner = Corner::top_left;  // clear of the line, which rises to the right
  plot.series.push_back(s);
  return plot;
}

TEST(SeriesPlotLogY, ExponentialIsAStraightLineWhereTheAxesSay) {
  const Series s = exponential(1.0, 10.0, 10.0, 0.0);  // no hole: 1 .. 1000
  const auto path = testing::output_dir() / "log_y_line.png";
  FigureOptions o;
  o.width_px = 800;
  const SeriesLayout layout = render_series_plot(path, log_plot(s), o);
  const Axes& ax = layout.axes;
  ASSERT_TRUE(ax.y_log());
  EXPECT_DOUBLE_EQ(ax.y_range().lo, 1.0);
  EXPECT_DOUBLE_EQ(ax.y_range().hi, 1000.0);
  const PngProbe png(path);
  for (double t : {0.8, 1.5, 2.6}) {  // right of the legend
    const int x = static_cast<int>(ax.px(t));
    const double row = line_row(png, x, *s.colour, static_cast<int>(ax.frame().y) + 2,
                                static_cast<int>(ax.frame().bottom()) - 2);
    ASSERT_GT(row, 0.0) << "no line found at t = " << t;
    // log10 y = t, within one pixel (1 / pixels per decade).
    EXPECT_NEAR(std::log10(ax.data_y(row)), ax.data_x(x + 0.5), 1.0 / ax.scale_y()) << t;
  }
}

TEST(SeriesPlotLogY, NonPositivePointsBreakTheLine) {
  for (double hole : {0.0, -50.0}) {
    const Series s = exponential(1.0, 1.0, 2.0, hole);
    const auto path = testing::output_dir() / "log_y_hole.png";
    FigureOptions o;
    o.width_px = 800;
    const SeriesLayout layout = render_series_plot(path, log_plot(s), o);
    const Axes& ax = layout.axes;
    EXPECT_DOUBLE_EQ(ax.y_range().lo, 1.0);  // the hole's values take no part in the range
    const PngProbe png(path);
    const int y0 = static_cast<int>(ax.frame().y) + 2;
    const int y1 = static_cast<int>(ax.frame().bottom()) - 2;
    // Over the hole only the round caps of the two ends may touch a pixel: nothing further than
    // the line width from (1 s, 10 Pa) and (2 s, 100 Pa), e.g. no line towards the frame edge.
    const double reach = 2.0 * o.line_width_pt * o.dpi / 72.0;
    const double ends[2][2] = {{ax.px(1.0), ax.py(10.0)}, {ax.px(2.0), ax.py(100.0)}};
    int stray = 0;
    for (int x = static_cast<int>(ax.px(1.0)) - 1; x <= static_cast<int>(ax.px(2.0)) + 1; ++x) {
      for (int y = y0; y <= y1; ++y) {
        if (line_coverage(png, x, y, *s.colour) == 0.0) continue;
        double d = 1e9;
        for (const auto& e : ends) d = std::min(d, std::hypot(x + 0.5 - e[0], y + 0.5 - e[1]));
        if (d > reach) ++stray;
      }
    }
    EXPECT_EQ(stray, 0) << "pixels of the line over the hole, y = " << hole;
    // Half-way through the hole, no line at all.
    EXPECT_LT(line_row(png, static_cast<int>(ax.px(1.5)), *s.colour, y0, y1), 0.0);
    // Either side the line is there.
    for (double t : {0.8, 2.5}) {
      const int x = static_cast<int>(ax.px(t));
      const double row = line_row(png, x, *s.colour, y0, y1);
      ASSERT_GT(row, 0.0) << "no line at t = " << t;
      EXPECT_NEAR(std::log10(ax.data_y(row)), ax.data_x(x + 0.5), 1.0 / ax.scale_y());
    }
  }
}

TEST(SeriesPlotLogY, SeriesWithoutPositiveValuesIsAnErrorNamingIt) {
  Series s = exponential(1.0, -1.0, 4.0, 0.0);  // all zero
  s.label = "consistent mode";
  const auto path = testing::output_dir() / "log_y_error.png";
  try {
    render_series_plot(path, log_plot(s), {});
    FAIL() << "accepted a series with no positive value";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'consistent mode'"), std::string::npos) << e.what();
  }
  // The same series on a linear axis is fine; on the right (linear) axis of a log plot too.
  SeriesPlot linear = log_plot(s);
  linear.y_log = false;
  EXPECT_NO_THROW(render_series_plot(path, linear, {}));
  SeriesPlot twin = log_plot(exponential(1.0, 10.0, 10.0, 0.0));
  s.axis = 1;
  twin.series.push_back(s);
  EXPECT_NO_THROW(render_series_plot(path, twin, {}));
  // A fixed range that is not positive.
  SeriesPlot fixed = log_plot(exponential(1.0, 10.0, 10.0, 0.0));
  fixed.y_range = Range{0.0, 100.0};
  EXPECT_THROW(render_series_plot(path, fixed, {}), InputError);
}

}  // namespace
}  // namespace frazil::render
