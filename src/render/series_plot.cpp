#include "render/series_plot.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "render/log_axis.hpp"

namespace frazil::render {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The range of the finite values of v (only the positive ones if `positive`), merged into r.
Range finite_range(const std::vector<double>& v, Range r = {kInf, -kInf}, bool positive = false) {
  for (double a : v) {
    if (!std::isfinite(a) || (positive && !(a > 0.0))) continue;
    r.lo = std::min(r.lo, a);
    r.hi = std::max(r.hi, a);
  }
  return r;
}

double widest_label(Canvas& canvas, Range r, int max_ticks, bool log) {
  double w = 0.0;
  if (log) {
    // Every decade labelled: the most labels draw_axes can choose (it fits them to the frame).
    for (const std::string& s : log_ticks(r, std::numeric_limits<int>::max()).labels) {
      w = std::max(w, canvas.text_width(s, canvas.font(1.0)));
    }
    return w;
  }
  const std::vector<double> t = nice_ticks(r, max_ticks);
  const TickFormat f = tick_format(t);
  for (double v : t) w = std::max(w, canvas.text_width(f.format(v), canvas.font(1.0)));
  return w;
}

}  // namespace

Series series_from_table(const CsvTable& table, std::string_view x_column,
                         std::string_view y_column, std::string label, int axis) {
  const auto x = table.column(x_column);
  const auto y = table.column(y_column);
  Series s;
  s.label = std::move(label);
  s.x.assign(x.begin(), x.end());
  s.y.assign(y.begin(), y.end());
  s.axis = axis;
  return s;
}

SeriesLayout draw_series_plot(Canvas& canvas, const PixelRect& cell, const SeriesPlot& plot) {
  if (plot.series.empty()) throw InputError("series plot '" + plot.title + "' has no series");
  Range xr{kInf, -kInf};
  Range yr[2] = {{kInf, -kInf}, {kInf, -kInf}};
  bool used[2] = {false, false};
  for (const auto& s : plot.series) {
    if (s.x.size() != s.y.size()) {
      throw InputError("series '" + s.label + "' has " + std::to_string(s.x.size()) +
                       " x values and " + std::to_string(s.y.size()) + " y values");
    }
    if (s.axis != 0 && s.axis != 1) {
      throw InputError("series '" + s.label + "': axis = " + std::to_string(s.axis) +
                       " (0 = left, 1 = right)");
    }
    const bool log = plot.y_log && s.axis == 0;
    if (log && !(finite_range(s.y, {kInf, -kInf}, true).hi > 0.0)) {
      throw InputError("series '" + s.label + "' of plot '" + plot.title +
                       "' has no positive value: it cannot be drawn on a logarithmic y axis");
    }
    xr = finite_range(s.x, xr);
    yr[s.axis] = finite_range(s.y, yr[s.axis], log);
    used[s.axis] = true;
  }
  xr = plot.x_range ? *plot.x_range : padded_if_degenerate(xr);
  if (plot.y_log) {
    if (plot.y_range && !(plot.y_range->lo > 0.0 && plot.y_range->hi > plot.y_range->lo)) {
      throw InputError(
          fmt::format("plot '{}': a logarithmic y axis needs 0 < lo < hi (got [{}, {}])",
                      plot.title, plot.y_range->lo, plot.y_range->hi));
    }
    // Only right-axis series: the left axis is drawn over [1, 10].
    yr[0] = plot.y_range ? *plot.y_range : used[0] ? decade_range(yr[0]) : Range{1.0, 10.0};
  } else {
    yr[0] = plot.y_range ? *plot.y_range
                         : nice_range(with_minimum_relative_span(yr[0], kMinimumRelativeSpan), 6);
  }
  yr[1] = plot.y2_range ? *plot.y2_range
                        : nice_range(with_minimum_relative_span(yr[1], kMinimumRelativeSpan), 6);

  const double pt = canvas.pt();
  const double label_h = canvas.text_height(canvas.font(1.1));
  const double side = 3.5 * pt + 2.5 * pt + 5.0 * pt + 1.6 * label_h + 6.0 * pt;
  const double left = side + widest_label(canvas, yr[0], 6, plot.y_log);
  const double right = used[1] ? side + widest_label(canvas, yr[1], 6, false) : 14.0 * pt;
  const double top = 2.6 * canvas.text_height(canvas.font(1.25)) + 6.0 * pt;
  const double bottom =
      6.0 * pt + 2.0 * canvas.text_height(canvas.font(1.0)) + 1.6 * label_h + 8.0 * pt;
  const PixelRect frame{cell.x + left, cell.y + top, std::max(16.0, cell.w - left - right),
                        std::max(16.0, cell.h - top - bottom)};
  SeriesLayout layout;
  layout.axes = Axes(frame, xr, yr[0], plot.y_log ? AxisScale::log10 : AxisScale::linear);
  if (used[1]) layout.axes2 = Axes(frame, xr, yr[1]);

  // A point is drawn if finite, and on a log axis positive; otherwise it breaks the line.
  const auto drawable = [&plot](const Series& s, std::size_t k) {
    return std::isfinite(s.x[k]) && std::isfinite(s.y[k]) &&
           (!plot.y_log || s.axis != 0 || s.y[k] > 0.0);
  };

  // Colours: by position in the palette unless given.
  std::vector<Rgb> colours;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    colours.push_back(plot.series[i].colour.value_or(palette_colour(i)));
  }
  // Axis colours: a twin-axis plot colours each y axis like its series when it has only one.
  Rgb axis_colour[2] = {kAxisColour, kAxisColour};
  if (used[1]) {
    for (int a = 0; a < 2; ++a) {
      int n = 0;
      std::size_t which = 0;
      for (std::size_t i = 0; i < plot.series.size(); ++i) {
        if (plot.series[i].axis == a) {
          ++n;
          which = i;
        }
      }
      if (n == 1) axis_colour[a] = colours[which];
    }
  }

  AxisStyle as;
  as.x_label = plot.x_label;
  as.x_unit = plot.x_unit;
  as.y_label = plot.y_label;
  as.y_unit = plot.y_unit;
  as.grid = plot.grid;
  as.y_colour = axis_colour[0];
  // Grid and frame first, lines over them; draw the axes again on top for crisp ticks.
  draw_axes(canvas, layout.axes, as);

  cairo_t* cr = canvas.cr();
  cairo_save(cr);
  cairo_rectangle(cr, frame.x, frame.y, frame.w, frame.h);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    const Axes& ax = s.axis == 0 ? layout.axes : *layout.axes2;
    bool pen_down = false;
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!drawable(s, k)) {
        pen_down = false;
        continue;
      }
      const double px = ax.px(s.x[k]);
      const double py = ax.py(s.y[k]);
      if (pen_down) {
        cairo_line_to(cr, px, py);
      } else {
        cairo_move_to(cr, px, py);
        pen_down = true;
      }
    }
    canvas.set_colour(colours[i]);
    canvas.set_line_width_pt(canvas.options().line_width_pt);
    if (s.dashed) {
      const double dash[] = {4.0 * pt, 2.5 * pt};
      cairo_set_dash(cr, dash, 2, 0.0);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_restore(cr);
  canvas.set_colour(kAxisColour);
  canvas.set_line_width_pt(0.8);
  cairo_rectangle(cr, frame.x, frame.y, frame.w, frame.h);
  cairo_stroke(cr);

  if (used[1]) {
    AxisStyle as2;
    as2.draw_x = false;
    as2.y_on_right = true;
    as2.y_label = plot.y2_label;
    as2.y_unit = plot.y2_unit;
    as2.y_colour = axis_colour[1];
    draw_axes(canvas, *layout.axes2, as2);
  }
  draw_title(canvas, frame, plot.title, std::nullopt);

  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    LegendEntry e;
    e.label = plot.series[i].label;
    e.colour = colours[i];
    e.width_pt = canvas.options().line_width_pt;
    e.dashed = plot.series[i].dashed;
    entries.push_back(e);
  }
  if (plot.series.size() > 1 || !plot.series.front().label.empty()) {
    Corner corner = Corner::top_left;
    if (plot.legend_corner) {
      corner = *plot.legend_corner;
    } else {
      // Sample the lines densely in pixels so that segments count, not only vertices.
      std::vector<std::array<double, 2>> pts;
      for (const auto& s : plot.series) {
        const Axes& ax = s.axis == 0 ? layout.axes : *layout.axes2;
        for (std::size_t k = 0; k < s.x.size(); ++k) {
          if (!drawable(s, k)) continue;
          const std::array<double, 2> p{ax.px(s.x[k]), ax.py(s.y[k])};
          if (k > 0 && drawable(s, k - 1)) {
            const std::array<double, 2> q{ax.px(s.x[k - 1]), ax.py(s.y[k - 1])};
            const int n = static_cast<int>(std::hypot(p[0] - q[0], p[1] - q[1]) / 4.0);
            for (int j = 1; j < n; ++j) {
              const double w = static_cast<double>(j) / n;
              pts.push_back({q[0] + w * (p[0] - q[0]), q[1] + w * (p[1] - q[1])});
            }
          }
          pts.push_back(p);
        }
      }
      corner = least_covered_corner(canvas, frame, entries, pts);
    }
    draw_legend(canvas, frame, entries, corner);
  }
  return layout;
}

SeriesLayout render_series_plot(const std::filesystem::path& path, const SeriesPlot& plot,
                                const FigureOptions& options) {
  options.validate();
  FigureOptions o = options;
  if (o.height_px == 0) o.height_px = std::max(64, static_cast<int>(0.6 * o.width_px));
  Canvas canvas(path, o);
  SeriesLayout layout = draw_series_plot(canvas, {0.0, 0.0, canvas.width(), canvas.height()}, plot);
  canvas.finish();
  return layout;
}

}  // namespace frazil::render
