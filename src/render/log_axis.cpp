#include "render/log_axis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "core/error.hpp"
#include "render/axes.hpp"

namespace frazil::render {

namespace {

constexpr double kTol = 1e-9;  // relative tolerance of "on a decade" and "inside the range"

double decade(int k) {
  return std::pow(10.0, k);
}

bool inside(double v, Range r) {
  return v >= r.lo * (1.0 - kTol) && v <= r.hi * (1.0 + kTol);
}

}  // namespace

Range decade_range(Range r) {
  if (!(std::isfinite(r.lo) && std::isfinite(r.hi) && r.lo > 0.0 && r.hi >= r.lo)) {
    throw InputError(fmt::format(
        "a logarithmic axis needs a range 0 < lo <= hi, both finite (got [{}, {}])", r.lo, r.hi));
  }
  int k0 = static_cast<int>(std::floor(std::log10(r.lo) + kTol));
  int k1 = static_cast<int>(std::ceil(std::log10(r.hi) - kTol));
  if (k1 <= k0) {  // lo = hi = 10^k: one decade either side
    --k0;
    ++k1;
  }
  return {decade(k0), decade(k1)};
}

bool decade_labels_are_powers(const std::vector<double>& ticks) {
  return std::any_of(ticks.begin(), ticks.end(),
                     [](double t) { return t < 0.01 * (1.0 - kTol) || t > 1000.0 * (1.0 + kTol); });
}

std::string log_tick_label(double v, bool powers) {
  int k = static_cast<int>(std::floor(std::log10(v) + kTol));
  double m = v / decade(k);
  if (std::abs(m - std::round(m)) > 1e-6 * m) return fmt::format("{:g}", v);  // not m x 10^k
  int mi = static_cast<int>(std::round(m));
  if (mi == 10) {
    mi = 1;
    ++k;
  }
  if (powers) return (mi == 1 ? std::string() : std::to_string(mi) + "×") + "10" + superscript(k);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, -k), v);
  return buf;
}

LogTicks log_ticks(Range r, int max_ticks) {
  LogTicks t;
  if (!(r.lo > 0.0 && r.hi > r.lo)) return t;
  const double e0 = std::log10(r.lo);
  const double e1 = std::log10(r.hi);
  const int k0 = static_cast<int>(std::ceil(e0 - kTol));   // lowest decade inside
  const int k1 = static_cast<int>(std::floor(e1 + kTol));  // highest decade inside
  const int lo_k = static_cast<int>(std::floor(e0 + kTol)) - 1;
  const int hi_k = static_cast<int>(std::ceil(e1 - kTol)) + 1;
  if (k1 - k0 + 1 >= 2) {
    // Decades; every step-th one labelled if there are too many.
    int step = 1;
    if (k1 - k0 + 1 > max_ticks) {
      step = std::max(1, static_cast<int>(std::lround(nice_step(k1 - k0, max_ticks))));
    }
    for (int k = k0; k <= k1; ++k) {
      const bool labelled = ((k % step) + step) % step == 0;
      (labelled ? t.major : t.minor).push_back(decade(k));
    }
    if (step == 1) {
      t.minor.clear();
      for (int k = lo_k; k <= hi_k; ++k) {
        for (int m = 2; m <= 9; ++m) {
          if (inside(m * decade(k), r)) t.minor.push_back(m * decade(k));
        }
      }
    }
  } else {
    // Less than two decades inside: 1, 2, 5 x 10^k labelled, the other m x 10^k minor.
    for (int k = lo_k; k <= hi_k; ++k) {
      for (int m = 1; m <= 9; ++m) {
        const double v = m * decade(k);
        if (!inside(v, r)) continue;
        (m == 1 || m == 2 || m == 5 ? t.major : t.minor).push_back(v);
      }
    }
    if (t.major.size() < 2) {
      // A range narrower than 1-2-5: the linear 1-2-5 ticks, linear labels.
      t.major = nice_ticks(r, max_ticks);
      t.minor.clear();
      const TickFormat f = tick_format(t.major);
      for (double v : t.major) t.labels.push_back(f.format(v) + f.factor);
      return t;
    }
  }
  const bool powers = decade_labels_are_powers(t.major);
  for (double v : t.major) t.labels.push_back(log_tick_label(v, powers));
  return t;
}

}  // namespace frazil::render
