// Colour maps against their published definitions, and the 1-2-5 tick rule.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "render/axes.hpp"
#include "render/colormap.hpp"

namespace frazil::render {
namespace {

void expect_rgb8(const Rgb& c, int r, int g, int b) {
  // Published 8-bit values: within half a level plus rounding of the published table.
  EXPECT_NEAR(c.r * 255.0, r, 0.6);
  EXPECT_NEAR(c.g * 255.0, g, 0.6);
  EXPECT_NEAR(c.b * 255.0, b, 0.6);
}

// Relative luminance (ITU-R BT.709 weights on sRGB linearised).
double luminance(const Rgb& c) {
  const auto lin = [](double u) {
    return u <= 0.04045 ? u / 12.92 : std::pow((u + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

TEST(Viridis, EndsAndMiddleMatchThePublishedHexValues) {
  const ColorMap m = ColorMap::viridis();
  expect_rgb8(m.colour(0.0), 0x44, 0x01, 0x54);  // #440154
  expect_rgb8(m.colour(1.0), 0xfd, 0xe7, 0x25);  // #fde725
  expect_rgb8(m.colour(0.5), 0x21, 0x91, 0x8c);  // #21918c, viridis(0.5) in matplotlib
}

TEST(Viridis, LuminanceIncreasesMonotonically) {
  const ColorMap m = ColorMap::viridis();
  for (int i = 1; i < ColorMap::kEntries; ++i) {
    EXPECT_GT(luminance(m.entry(i)), luminance(m.entry(i - 1))) << "entry " << i;
  }
}

TEST(CoolWarm, BlueNeutralRedAndSymmetricLightness) {
  const ColorMap m = ColorMap::coolwarm();
  expect_rgb8(m.colour(0.0), 59, 76, 192);
  expect_rgb8(m.colour(1.0), 180, 4, 38);
  // Entries 127 and 128 straddle t = 0.5, the neutral grey (221, 221, 221).
  const Rgb mid = m.entry(128);
  EXPECT_NEAR(mid.r, mid.g, 0.03);
  EXPECT_NEAR(mid.g, mid.b, 0.03);
  EXPECT_NEAR(mid.r * 255.0, 221.0, 3.0);
  // Lightness rises to the middle then falls, as a diverging map must.
  for (int i = 1; i < 120; ++i) EXPECT_GT(luminance(m.entry(i)), luminance(m.entry(i - 1)));
  for (int i = 137; i < ColorMap::kEntries; ++i) {
    EXPECT_LT(luminance(m.entry(i)), luminance(m.entry(i - 1)));
  }
}

TEST(ColorMap, ClampsOutOfRangeAndColoursNan) {
  const ColorMap m = ColorMap::viridis();
  const ColorRange r{2.0, 4.0};
  const Rgb lo = m.colour(-10.0, r);
  const Rgb hi = m.colour(99.0, r);
  EXPECT_DOUBLE_EQ(lo.r, m.entry(0).r);
  EXPECT_DOUBLE_EQ(hi.g, m.entry(255).g);
  const Rgb nan = m.colour(std::numeric_limits<double>::quiet_NaN(), r);
  EXPECT_DOUBLE_EQ(nan.r, m.nan_colour().r);
  EXPECT_EQ(ColorMap::index_of(0.5), 128);
  EXPECT_EQ(ColorMap::index_of(1.0), 255);
}

TEST(ColorMap, InverseLookUpRecoversTheParameter) {
  const ColorMap m = ColorMap::viridis();
  for (double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    double d = 1.0;
    EXPECT_NEAR(m.parameter_of(m.colour(t), &d), t, 1.0 / ColorMap::kEntries) << t;
    EXPECT_EQ(d, 0.0);
  }
}

TEST(ColorMap, UnknownNameListsTheValidOnes) {
  try {
    ColorMap::by_name("jet");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("viridis"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("coolwarm"), std::string::npos);
  }
}

TEST(ColorRange, DataRangeIgnoresNanAndCanBeSymmetric) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ColorRange r = data_range({1.0, nan, -3.0, 2.0});
  EXPECT_EQ(r.lo, -3.0);
  EXPECT_EQ(r.hi, 2.0);
  const ColorRange s = data_range({1.0, nan, -3.0, 2.0}, true);
  EXPECT_EQ(s.lo, -3.0);
  EXPECT_EQ(s.hi, 3.0);
}

TEST(NiceTicks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  const std::vector<double> t = nice_ticks({0.0, 0.1}, 6);
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], 0.02 * i, 1e-15);
  // Span 15.9: step 1 gives 16 ticks, 2 gives 8, 5 gives 0, 5, 10.
  const std::vector<double> u = nice_ticks({-3.7, 12.2}, 6);
  ASSERT_EQ(u.size(), 3u);
  EXPECT_DOUBLE_EQ(u[0], 0.0);
  EXPECT_DOUBLE_EQ(u[1], 5.0);
  EXPECT_DOUBLE_EQ(u[2], 10.0);
  for (double span : {0.37, 7.0, 123.0, 4.5e-5, 9.9e6}) {
    const double s = nice_step(span, 6);
    const double m = s / std::pow(10.0, std::floor(std::log10(s) + 1e-12));
    const bool one = std::abs(m - 1.0) < 1e-9;
    const bool two = std::abs(m - 2.0) < 1e-9;
    const bool five = std::abs(m - 5.0) < 1e-9;
    EXPECT_TRUE(one || two || five) << span << " -> " << s;
    EXPECT_LE(std::floor(span / s + 1e-9) + 1, 6.0);
    // The next finer 1-2-5 step would give too many ticks.
    const double finer = five ? s / 2.5 : s / 2.0;
    EXPECT_GT(std::floor(span / finer + 1e-9) + 1, 6.0) << span;
  }
}

TEST(TickFormat, DigitsFollowTheStepAndSmallValuesGetAFactor) {
  EXPECT_EQ(tick_format({0.0, 0.02, 0.04}).format(0.04), "0.04");
  EXPECT_EQ(tick_format({0.0, 0.5, 1.0}).format(1.0), "1.0");
  EXPECT_EQ(tick_format({0.0, 500.0, 1000.0}).format(500.0), "500");
  const TickFormat f = tick_format({0.0, 2e-5, 4e-5});
  EXPECT_EQ(f.format(4e-5), "4");
  EXPECT_EQ(f.factor, "×10⁻⁵");
  EXPECT_EQ(tick_format({-1.0, 0.0, 1.0}).format(-1.0), "−1");
  EXPECT_EQ(axis_label("Pressure drop", "Pa"), "Pressure drop [Pa]");
  EXPECT_EQ(axis_label("Solid fraction", "-"), "Solid fraction [–]");
  EXPECT_EQ(axis_label("Force", "N", "×10⁻⁵"), "Force [×10⁻⁵ N]");
  EXPECT_EQ(format_time(0.5), "t = 0.500 s");
}

}  // namespace
}  // namespace frazil::render
