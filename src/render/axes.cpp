#include "render/axes.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "render/log_axis.hpp"

namespace frazil::render {

namespace {
constexpr Rgb kMinorGridColour{0.945, 0.945, 0.945};  // the 2..9 x 10^k lines of a log axis
}  // namespace

double nice_step(double span, int max_ticks) {
  const int intervals = std::max(1, max_ticks - 1);
  const double raw = span / intervals;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    const double step = m * mag;
    // Number of ticks of this step inside the span, at worst.
    if (std::floor(span / step + 1e-9) + 1 <= max_ticks) return step;
  }
  return 10.0 * mag;
}

std::vector<double> nice_ticks(Range r, int max_ticks) {
  if (!(r.hi > r.lo)) return {r.lo};
  const double step = nice_step(r.span(), max_ticks);
  const double first = std::ceil(r.lo / step - 1e-9);
  const double last = std::floor(r.hi / step + 1e-9);
  std::vector<double> ticks;
  for (double k = first; k <= last; k += 1.0) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

Range nice_range(Range r, int max_ticks) {
  r = padded_if_degenerate(r);
  const double step = nice_step(r.span(), max_ticks);
  return {std::floor(r.lo / step + 1e-9) * step, std::ceil(r.hi / step - 1e-9) * step};
}

Range padded_if_degenerate(Range r) {
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi)) return {0.0, 1.0};
  if (r.hi > r.lo) return r;
  const double pad = r.lo != 0.0 ? 0.05 * std::abs(r.lo) : 1.0;
  return {r.lo - pad, r.hi + pad};
}

Range with_minimum_relative_span(Range r, double fraction) {
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || r.hi < r.lo) return r;
  const double need = fraction * std::max(std::abs(r.lo), std::abs(r.hi));
  if (r.span() >= need) return r;
  const double mid = 0.5 * (r.lo + r.hi);
  return {mid - 0.5 * need, mid + 0.5 * need};
}

std::string superscript(int n) {
  static const char* kDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = n < 0 ? "⁻" : "";
  const std::string digits = std::to_string(std::abs(n));
  for (char c : digits) s += kDigits[c - '0'];
  return s;
}

std::string TickFormat::format(double v) const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v / scale);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    // "-0.00" for a tiny negative value: print as zero.
    bool all_zero = s.find_first_not_of("-0.") == std::string::npos;
    if (all_zero) s.erase(0, 1);
  }
  if (s.size() > 0 && s[0] == '-') s = "−" + s.substr(1);  // typographic minus
  return s;
}

TickFormat tick_format(const std::vector<double>& ticks) {
  TickFormat f;
  double max_abs = 0.0;
  for (double t : ticks) max_abs = std::max(max_abs, std::abs(t));
  double step = 0.0;
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    const double d = std::abs(ticks[i] - ticks[i - 1]);
    step = step == 0.0 ? d : std::min(step, d);
  }
  if (step == 0.0) step = max_abs > 0.0 ? max_abs : 1.0;
  if (max_abs > 0.0) {
    const int e = static_cast<int>(std::floor(std::log10(max_abs)));
    if (e >= 5 || e <= -3) {
      f.scale = std::pow(10.0, e);
      f.factor = "×10" + superscript(e);
    }
  }
  const double scaled_step = step / f.scale;
  f.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(scaled_step) + 1e-9)));
  // A step of 2.5, 0.25, ... would need one more digit; 1-2-5 steps do not.
  f.decimals = std::min(f.decimals, 12);
  return f;
}

std::string axis_label(std::string_view label, std::string_view unit, std::string_view factor) {
  std::string u(unit);
  if (u == "-" || u == "1") u = factor.empty() ? "–" : "";
  std::string inside(factor);
  if (!u.empty()) inside += (inside.empty() ? "" : " ") + u;
  std::string s(label);
  if (!inside.empty()) s += (s.empty() ? "[" : " [") + inside + "]";
  return s;
}

std::string format_time(double t) {
  char buf[64];
  if (std::abs(t) >= 0.01 || t == 0.0) {
    std::snprintf(buf, sizeof buf, "t = %.3f s", t);
  } else {
    std::snprintf(buf, sizeof buf, "t = %.3g s", t);
  }
  return buf;
}

Axes::Axes(PixelRect frame, Range x, Range y, AxisScale y_scale)
    : frame_(frame), x_(padded_if_degenerate(x)), y_(padded_if_degenerate(y)) {
  sx_ = frame_.w / x_.span();
  sy_ = frame_.h / y_.span();
  if (y_scale == AxisScale::log10) {
    y_ = y.hi > y.lo ? y : decade_range(y);
    if (!(std::isfinite(y_.lo) && std::isfinite(y_.hi) && y_.lo > 0.0)) {
      throw InputError(
          fmt::format("a logarithmic y axis needs 0 < lo < hi (got [{}, {}])", y.lo, y.hi));
    }
    y_log_ = true;
    log_lo_ = std::log10(y_.lo);
    sy_ = frame_.h / (std::log10(y_.hi) - log_lo_);
  }
}

Axes Axes::equal_aspect(PixelRect available, Range x, Range y) {
  x = padded_if_degenerate(x);
  y = padded_if_degenerate(y);
  const double s = std::min(available.w / x.span(), available.h / y.span());
  PixelRect f{available.x, available.y, s * x.span(), s * y.span()};
  f.x += 0.5 * (available.w - f.w);
  return Axes(f, x, y);
}

void draw_axes(Canvas& canvas, const Axes& axes, const AxisStyle& style) {
  cairo_t* cr = canvas.cr();
  const PixelRect& f = axes.frame();
  const double pt = canvas.pt();
  const double tick_len = 3.5 * pt;
  const TextStyle base = canvas.font(1.0);

  const std::vector<double> xt = nice_ticks(axes.x_range(), style.max_ticks_x);
  // y ticks: values, labels, the label factor, and unlabelled minor ticks (log axis only).
  std::vector<double> yt;
  std::vector<std::string> y_labels;
  std::vector<double> y_minor;
  std::string y_factor;
  if (axes.y_log()) {
    // Decade labels are short: as many as fit two text heights apart (at least max_ticks_y).
    const int fit = static_cast<int>(f.h / (2.0 * canvas.text_height(base)));
    LogTicks lt = log_ticks(axes.y_range(), std::max(style.max_ticks_y, fit));
    yt = std::move(lt.major);
    y_labels = std::move(lt.labels);
    // Minor ticks only where they stay apart: at least 1.5 pt between neighbours.
    std::vector<double> all = yt;
    all.insert(all.end(), lt.minor.begin(), lt.minor.end());
    std::sort(all.begin(), all.end());
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < all.size(); ++i) {
      gap = std::min(gap, std::abs(axes.py(all[i - 1]) - axes.py(all[i])));
    }
    if (gap >= 1.5 * pt) y_minor = std::move(lt.minor);
  } else {
    yt = nice_ticks(axes.y_range(), style.max_ticks_y);
    const TickFormat yf = tick_format(yt);
    for (double t : yt) y_labels.push_back(yf.format(t));
    y_factor = yf.factor;
  }

  if (style.grid) {
    if (!y_minor.empty()) {
      canvas.set_colour(kMinorGridColour);
      canvas.set_line_width_pt(0.4);
      for (double t : y_minor) {
        const double y = std::round(axes.py(t)) + 0.5;
        cairo_move_to(cr, f.x, y);
        cairo_line_to(cr, f.right(), y);
      }
      cairo_stroke(cr);
    }
    canvas.set_colour(kGridColour);
    canvas.set_line_width_pt(0.5);
    if (style.draw_x) {
      for (double t : xt) {
        const double x = std::round(axes.px(t)) + 0.5;
        cairo_move_to(cr, x, f.y);
        cairo_line_to(cr, x, f.bottom());
      }
    }
    for (double t : yt) {
      const double y = std::round(axes.py(t)) + 0.5;
      cairo_move_to(cr, f.x, y);
      cairo_line_to(cr, f.right(), y);
    }
    cairo_stroke(cr);
  }

  // Frame.
  canvas.set_colour(kAxisColour);
  canvas.set_line_width_pt(0.8);
  cairo_rectangle(cr, f.x, f.y, f.w, f.h);
  cairo_stroke(cr);

  // x ticks and labels.
  if (style.draw_x) {
    const TickFormat xf = tick_format(xt);
    TextStyle ts = base;
    ts.h = HAlign::centre;
    ts.v = VAlign::top;
    for (double t : xt) {
      const double x = axes.px(t);
      cairo_move_to(cr, x, f.bottom());
      cairo_line_to(cr, x, f.bottom() + tick_len);
      canvas.set_colour(kAxisColour);
      cairo_stroke(cr);
      canvas.text(x, f.bottom() + tick_len + 2.5 * pt, xf.format(t), ts);
    }
    TextStyle ls = canvas.font(1.1);
    ls.h = HAlign::centre;
    ls.v = VAlign::top;
    const double label_y = f.bottom() + tick_len + 2.5 * pt + canvas.text_height(ts) + 5.0 * pt;
    canvas.text(f.x + 0.5 * f.w, label_y, axis_label(style.x_label, style.x_unit, xf.factor), ls);
  }

  // y ticks and labels.
  TextStyle ts = base;
  ts.colour = style.y_colour;
  ts.v = VAlign::middle;
  ts.h = style.y_on_right ? HAlign::left : HAlign::right;
  const double side = style.y_on_right ? f.right() : f.x;
  const double dir = style.y_on_right ? 1.0 : -1.0;
  double widest = 0.0;
  for (double t : y_minor) {
    const double y = axes.py(t);
    cairo_move_to(cr, side, y);
    cairo_line_to(cr, side + dir * 0.55 * tick_len, y);
  }
  canvas.set_colour(style.y_colour);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < yt.size(); ++i) {
    const double y = axes.py(yt[i]);
    cairo_move_to(cr, side, y);
    cairo_line_to(cr, side + dir * tick_len, y);
    canvas.set_colour(style.y_colour);
    cairo_stroke(cr);
    const std::string& label = y_labels[i];
    widest = std::max(widest, canvas.text_width(label, ts));
    canvas.text(side + dir * (tick_len + 2.5 * pt), y, label, ts);
  }
  TextStyle ls = canvas.font(1.1);
  ls.colour = style.y_colour;
  ls.h = HAlign::centre;
  ls.angle_deg = 90.0;
  ls.v = style.y_on_right ? VAlign::top : VAlign::bottom;
  const double label_x = side + dir * (tick_len + 2.5 * pt + widest + 5.0 * pt);
  canvas.text(label_x, f.y + 0.5 * f.h, axis_label(style.y_label, style.y_unit, y_factor), ls);
}

double title_width(Canvas& canvas, std::string_view title, std::optional<double> time) {
  TextStyle ts = canvas.font(1.25);
  ts.bold = true;
  const double gap = 5.0 * canvas.pt();
  return canvas.text_width(title, ts) +
         (time ? 3.0 * gap + canvas.text_width(format_time(*time), canvas.font(1.1)) : 0.0);
}

void draw_title(Canvas& canvas, const PixelRect& frame, std::string_view title,
                std::optional<double> time, const PixelRect* bounds) {
  const double gap = 5.0 * canvas.pt();
  TextStyle ts = canvas.font(1.25);
  ts.bold = true;
  ts.v = VAlign::bottom;
  TextStyle tt = canvas.font(1.1);
  tt.v = VAlign::bottom;
  const std::string t_text = time ? format_time(*time) : std::string();
  const double needed =
      canvas.text_width(title, ts) + 3.0 * gap + (time ? canvas.text_width(t_text, tt) : 0.0);
  if (needed <= frame.w) {
    // Title at the left, time at the right of the frame.
    canvas.text(frame.x, frame.y - gap, title, ts);
    tt.h = HAlign::right;
    if (time) canvas.text(frame.right(), frame.y - gap, t_text, tt);
    return;
  }
  // A narrow frame: title and time as one line centred over it (spilling into the margins).
  const double w_title = canvas.text_width(title, ts);
  const double w_time = time ? 3.0 * gap + canvas.text_width(t_text, tt) : 0.0;
  double x0 = frame.x + 0.5 * frame.w - 0.5 * (w_title + w_time);
  if (bounds) {
    x0 = std::min(x0, bounds->right() - gap - (w_title + w_time));
    x0 = std::max(x0, bounds->x + gap);
  }
  canvas.text(x0, frame.y - gap, title, ts);
  if (time) canvas.text(x0 + w_title + 3.0 * gap, frame.y - gap, t_text, tt);
}

}  // namespace frazil::render
