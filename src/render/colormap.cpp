#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "render/colormap_tables.hpp"

namespace frazil::render {

double ColorRange::normalise(double v) const {
  if (std::isnan(v)) return v;
  const double span = hi - lo;
  if (!(span > 0.0)) return 0.5;
  return std::clamp((v - lo) / span, 0.0, 1.0);
}

ColorRange data_range(const std::vector<double>& values, bool symmetric) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo > hi) return symmetric ? ColorRange{-1.0, 1.0} : ColorRange{0.0, 1.0};
  if (symmetric) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    return m > 0.0 ? ColorRange{-m, m} : ColorRange{-1.0, 1.0};
  }
  return {lo, hi};
}

ColorMap::ColorMap(std::string name, const std::vector<Rgb>& anchors, Rgb nan_colour)
    : name_(std::move(name)), nan_colour_(nan_colour) {
  if (anchors.size() < 2) {
    throw InputError("colour map '" + name_ + "' needs at least 2 anchors, got " +
                     std::to_string(anchors.size()));
  }
  if (anchors.size() == static_cast<std::size_t>(kEntries)) {
    std::copy(anchors.begin(), anchors.end(), lut_.begin());
    return;
  }
  const double last = static_cast<double>(anchors.size() - 1);
  for (int i = 0; i < kEntries; ++i) {
    const double s = last * i / (kEntries - 1);
    const auto k = std::min(static_cast<std::size_t>(s), anchors.size() - 2);
    const double w = s - static_cast<double>(k);
    const Rgb& a = anchors[k];
    const Rgb& b = anchors[k + 1];
    lut_[static_cast<std::size_t>(i)] = {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g),
                                         a.b + w * (b.b - a.b)};
  }
}

ColorMap ColorMap::viridis() {
  return ColorMap("viridis", {tables::kViridis.begin(), tables::kViridis.end()},
                  Rgb{0.75, 0.75, 0.75});
}

ColorMap ColorMap::coolwarm() {
  // NaN: a dark grey-green that belongs to neither half of the map.
  return ColorMap("coolwarm", {tables::kCoolWarm.begin(), tables::kCoolWarm.end()},
                  Rgb{0.35, 0.40, 0.35});
}

std::vector<std::string> ColorMap::names() {
  return {"viridis", "coolwarm"};
}

ColorMap ColorMap::by_name(std::string_view name) {
  if (name == "viridis") return viridis();
  if (name == "coolwarm") return coolwarm();
  std::string valid;
  for (const auto& n : names()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown colour map '" + std::string(name) + "' (valid: " + valid + ")");
}

int ColorMap::index_of(double t) {
  if (std::isnan(t)) return -1;
  const double s = std::clamp(t, 0.0, 1.0) * kEntries;
  return std::min(static_cast<int>(s), kEntries - 1);
}

Rgb ColorMap::colour(double t) const {
  const int i = index_of(t);
  return i < 0 ? nan_colour_ : entry(i);
}

double ColorMap::parameter_of(const Rgb& c, double* distance) const {
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kEntries; ++i) {
    const Rgb& e = entry(i);
    const double d2 =
        (e.r - c.r) * (e.r - c.r) + (e.g - c.g) * (e.g - c.g) + (e.b - c.b) * (e.b - c.b);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  if (distance) *distance = std::sqrt(best_d2);
  return (best + 0.5) / kEntries;
}

Rgb palette_colour(std::size_t i) {
  static constexpr std::array<Rgb, 10> kTab10 = {
      rgb8(31, 119, 180),  rgb8(255, 127, 14), rgb8(44, 160, 44),   rgb8(214, 39, 40),
      rgb8(148, 103, 189), rgb8(140, 86, 75),  rgb8(227, 119, 194), rgb8(127, 127, 127),
      rgb8(188, 189, 34),  rgb8(23, 190, 207)};
  return kTab10[i % kTab10.size()];
}

}  // namespace frazil::render
