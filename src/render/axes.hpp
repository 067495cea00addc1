#pragma once
// Axes: the data-to-pixel transform of a plot frame, "nice" ticks and the drawing of a frame
// with ticks, tick labels, axis labels with units, a title and the simulation time.
//
// Ticks follow the classic 1-2-5 rule (P. S. Heckbert, "Nice numbers for graph labels",
// Graphics Gems, 1990): the step is 1, 2 or 5 times a power of ten, the smallest such step that
// gives at most max_ticks ticks in the range. Tick labels show the digits the step needs; when
// the magnitudes are very large or small (exponent >= 5 or <= -3) the values are shown scaled and
// the axis label carries the factor, e.g. "Contact force [×10⁻⁵ N]". A y axis can be
// logarithmic (AxisScale::log10): decade ticks and labels from log_axis.hpp.

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/canvas.hpp"

namespace frazil::render {

struct PixelRect {
  double x = 0.0;
  double y = 0.0;
  double w = 0.0;
  double h = 0.0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
};

struct Range {
  double lo = 0.0;
  double hi = 1.0;
  double span() const { return hi - lo; }
};

// The 1-2-5 step for at most max_ticks ticks over `span` (> 0).
double nice_step(double span, int max_ticks);
// Multiples of the nice step within [r.lo, r.hi] (with a tolerance of 1e-9 step at the ends).
// A degenerate range returns its single value.
std::vector<double> nice_ticks(Range r, int max_ticks = 6);
// The range widened outwards to the nearest multiples of the nice step (for time series).
Range nice_range(Range r, int max_ticks = 6);
// A degenerate or non-finite range made usable: [v - 1, v + 1] style padding around v.
Range padded_if_degenerate(Range r);
// The range widened about its middle to span at least `fraction` x max(|lo|, |hi|), so that a
// nearly flat series (a fixed flow rate, 2.499996 ... 2.500006) is drawn flat and does not show
// its round-off as spikes; a wider range, or a non-finite one, is returned as it is.
Range with_minimum_relative_span(Range r, double fraction);
// The smallest relative span of a time series' linear y axis (1 % of its largest magnitude).
inline constexpr double kMinimumRelativeSpan = 0.01;

// How tick values are printed: value / scale with `decimals` digits; `factor` is the text
// for the axis label ("×10⁻⁵"), empty when scale = 1.
struct TickFormat {
  double scale = 1.0;
  int decimals = 0;
  std::string factor;
  std::string format(double v) const;
};
TickFormat tick_format(const std::vector<double>& ticks);

// "label [unit]"; "label [factor unit]" with a factor; no brackets if both are empty;
// unit "-" or "1" is shown as "[–]" (dimensionless).
std::string axis_label(std::string_view label, std::string_view unit, std::string_view factor = {});
// "t = 0.500 s": three decimals for t >= 0.01 s, otherwise three significant digits.
std::string format_time(double t);
// Superscript exponent text, e.g. -5 -> "⁻⁵".
std::string superscript(int n);

// How data values map to pixels along an axis: affinely, or affinely in log10(value).
enum class AxisScale { linear, log10 };

// The map of a data window onto a pixel frame (y up in data, down in pixels): affine, or with
// AxisScale::log10 affine in log10(y) (equal decades get equal heights; y <= 0 has no pixel:
// py() is then not finite).
class Axes {
 public:
  Axes() = default;
  // A log10 y range must satisfy 0 < lo < hi (InputError otherwise; lo = hi is widened to the
  // decades around it).
  Axes(PixelRect frame, Range x, Range y, AxisScale y_scale = AxisScale::linear);
  // The largest frame inside `available` with the same scale in x and y (the domain drawn to
  // scale), centred horizontally and aligned to the top of `available`.
  static Axes equal_aspect(PixelRect available, Range x, Range y);

  double px(double x) const { return frame_.x + (x - x_.lo) * sx_; }
  double py(double y) const {
    return y_log_ ? frame_.bottom() - (std::log10(y) - log_lo_) * sy_
                  : frame_.bottom() - (y - y_.lo) * sy_;
  }
  double data_x(double px) const { return x_.lo + (px - frame_.x) / sx_; }
  double data_y(double py) const {
    return y_log_ ? std::pow(10.0, log_lo_ + (frame_.bottom() - py) / sy_)
                  : y_.lo + (frame_.bottom() - py) / sy_;
  }
  // Pixels per data unit along x and y (along a log10 y axis: pixels per decade).
  double scale_x() const { return sx_; }
  double scale_y() const { return sy_; }
  const PixelRect& frame() const { return frame_; }
  const Range& x_range() const { return x_; }
  const Range& y_range() const { return y_; }
  bool y_log() const { return y_log_; }

 private:
  PixelRect frame_;
  Range x_, y_;
  double sx_ = 1.0;
  double sy_ = 1.0;
  bool y_log_ = false;
  double log_lo_ = 0.0;  // log10(y_.lo) on a log10 y axis
};

struct AxisStyle {
  std::string x_label;
  std::string x_unit;
  std::string y_label;
  std::string y_unit;
  int max_ticks_x = 8;
  int max_ticks_y = 6;
  bool grid = false;           // light grid lines at the ticks
  bool draw_x = true;          // x ticks and label (off for the second y axis)
  bool y_on_right = false;     // the y axis on the right side of the frame (a second y axis)
  Rgb y_colour = kAxisColour;  // colour of the y ticks and label (series colour for twin axes)
};

// Frame, ticks (outwards), tick labels and axis labels. Returns the pixel extent used by the
// y tick labels (for placing a label further out).
void draw_axes(Canvas& canvas, const Axes& axes, const AxisStyle& style);
// Title at the top-left above the frame, the simulation time (if any) at the top-right. If they
// do not fit over the frame, they form one line centred over it, kept inside `bounds` if given.
void draw_title(Canvas& canvas, const PixelRect& frame, std::string_view title,
                std::optional<double> time, const PixelRect* bounds = nullptr);
// Width in pixels of the title line (title, gap, time).
double title_width(Canvas& canvas, std::string_view title, std::optional<double> time);

}  // namespace frazil::render
