#pragma once
// Logarithmic (base 10) axes: the default range widened to whole decades, the ticks and their
// labels. Used by Axes (axes.hpp) for a y axis with AxisScale::log10.
//
// Major ticks are the decades 10^k inside the range. When there are more than max_ticks of them,
// every s-th decade is labelled, s the 1-2-5 step of the exponents (nice_step, Heckbert 1990),
// and the other decades become minor ticks. With a label on every decade the minor ticks are
// 2..9 x 10^k (the classic log-paper grid). A range holding fewer than two decades (a fixed
// y_range such as [2, 80]) is labelled at 1, 2 and 5 x 10^k instead, or with the linear 1-2-5
// ticks if even those are fewer than two.
//
// Labels: plain numbers ("0.01", "1", "1000") when every labelled value lies in [0.01, 1000],
// otherwise powers of ten for the whole axis ("10⁰", "10⁴", "2×10⁵") so that labels stay short
// and alike; see decade_labels_are_powers().

#include <string>
#include <vector>

namespace frazil::render {

struct Range;

// [10^floor(log10 lo), 10^ceil(log10 hi)] for 0 < lo <= hi; a single decade value 10^k (lo = hi =
// 10^k) gives [10^(k-1), 10^(k+1)]. InputError unless 0 < lo <= hi, both finite.
Range decade_range(Range r);

struct LogTicks {
  std::vector<double> major;        // labelled, increasing
  std::vector<double> minor;        // unlabelled, increasing, none equal to a major tick
  std::vector<std::string> labels;  // one per major tick
};

// Ticks of the log axis over [r.lo, r.hi] (0 < lo < hi), at most max_ticks labelled ones.
LogTicks log_ticks(Range r, int max_ticks = 6);

// True if the decade labels of `ticks` are written as powers of ten (some tick outside
// [0.01, 1000]).
bool decade_labels_are_powers(const std::vector<double>& ticks);

// The label of a positive tick value m x 10^k (m = 1..9 integral): "10ᵏ" or "m×10ᵏ" if
// `powers`, else the plain decimal number ("0.05", "200").
std::string log_tick_label(double v, bool powers);

}  // namespace frazil::render
