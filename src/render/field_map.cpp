#include "render/field_map.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace frazil::render {

void Polygons2D::add_polygon(std::span<const std::array<double, 2>> corners) {
  if (!vertices.empty()) {
    throw InputError("Polygons2D::add_polygon needs the coordinate form (no vertex indices)");
  }
  if (offsets.empty()) offsets.push_back(0);
  points.insert(points.end(), corners.begin(), corners.end());
  offsets.push_back(static_cast<Index>(points.size()));
}

void Polygons2D::validate() const {
  if (offsets.empty() || offsets.front() != 0) {
    throw InputError("polygon mesh: offsets must start with 0");
  }
  const std::size_t n_refs = vertices.empty() ? points.size() : vertices.size();
  for (Index c = 0; c < n_cells(); ++c) {
    const Index a = offsets[static_cast<std::size_t>(c)];
    const Index b = offsets[static_cast<std::size_t>(c) + 1];
    if (b - a < 3) {
      throw InputError("polygon mesh: cell " + std::to_string(c) + " has " + std::to_string(b - a) +
                       " points (need >= 3)");
    }
  }
  if (static_cast<std::size_t>(offsets.back()) != n_refs) {
    throw InputError("polygon mesh: last offset " + std::to_string(offsets.back()) +
                     " != number of " + (vertices.empty() ? "points " : "vertex indices ") +
                     std::to_string(n_refs));
  }
  for (Index v : vertices) {
    if (v < 0 || static_cast<std::size_t>(v) >= points.size()) {
      throw InputError("polygon mesh: vertex index " + std::to_string(v) + " outside [0, " +
                       std::to_string(points.size()) + ")");
    }
  }
}

namespace {

Range bounds(const std::vector<std::array<double, 2>>& points, std::size_t k) {
  Range r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& p : points) {
    r.lo = std::min(r.lo, p[k]);
    r.hi = std::max(r.hi, p[k]);
  }
  if (points.empty()) return {0.0, 1.0};
  return r;
}

}  // namespace

Range Polygons2D::x_bounds() const {
  return bounds(points, 0);
}
Range Polygons2D::y_bounds() const {
  return bounds(points, 1);
}

ColorRange field_range(std::span<const double> values, const FieldStyle& style) {
  ColorRange r = data_range(std::vector<double>(values.begin(), values.end()), style.symmetric);
  if (style.vmin) r.lo = *style.vmin;
  if (style.vmax) r.hi = *style.vmax;
  if ((style.vmin || style.vmax) && !(r.hi > r.lo)) {
    throw InputError("field '" + style.quantity + "': colour range [" + std::to_string(r.lo) +
                     ", " + std::to_string(r.hi) + "] is empty (need vmin < vmax)");
  }
  return r;
}

void draw_field(Canvas& canvas, const Axes& axes, const Polygons2D& polygons,
                std::span<const double> values, const ColorMap& map, const ColorRange& range,
                const FieldStyle& style) {
  polygons.validate();
  const Index n = polygons.n_cells();
  if (values.size() != static_cast<std::size_t>(n)) {
    throw InputError("field '" + style.quantity + "' has " + std::to_string(values.size()) +
                     " values for " + std::to_string(n) + " cells");
  }
  // Bucket cells by colour-map entry; the last bucket holds NaN cells.
  constexpr int kNan = ColorMap::kEntries;
  std::vector<Index> count(ColorMap::kEntries + 2, 0);
  std::vector<int> bucket(static_cast<std::size_t>(n));
  for (Index c = 0; c < n; ++c) {
    const int i = ColorMap::index_of(range.normalise(values[static_cast<std::size_t>(c)]));
    bucket[static_cast<std::size_t>(c)] = i < 0 ? kNan : i;
    ++count[static_cast<std::size_t>(bucket[static_cast<std::size_t>(c)]) + 1];
  }
  for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
  std::vector<Index> order(static_cast<std::size_t>(n));
  {
    std::vector<Index> fill(count.begin(), count.end() - 1);
    for (Index c = 0; c < n; ++c) {
      order[static_cast<std::size_t>(fill[static_cast<std::size_t>(bucket[c])]++)] = c;
    }
  }

  cairo_t* cr = canvas.cr();
  const PixelRect& f = axes.frame();
  cairo_save(cr);
  cairo_rectangle(cr, f.x, f.y, f.w, f.h);
  cairo_clip(cr);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  const auto add_cell = [&](Index c) {
    const Index a = polygons.offsets[static_cast<std::size_t>(c)];
    const Index b = polygons.offsets[static_cast<std::size_t>(c) + 1];
    for (Index k = a; k < b; ++k) {
      const Index p =
          polygons.vertices.empty() ? k : polygons.vertices[static_cast<std::size_t>(k)];
      const auto& xy = polygons.points[static_cast<std::size_t>(p)];
      if (k == a) {
        cairo_move_to(cr, axes.px(xy[0]), axes.py(xy[1]));
      } else {
        cairo_line_to(cr, axes.px(xy[0]), axes.py(xy[1]));
      }
    }
    cairo_close_path(cr);
  };
  // Raster output: fills without anti-aliasing tile the plane exactly (every pixel takes the
  // colour of the cell holding its centre: no seams, exact colour-map colours). Vector output is
  // anti-aliased by the viewer, so each group is also stroked with a hairline of its own colour.
  const bool raster = canvas.options().format == ImageFormat::png;
  const double seam_px = std::min(0.75, 0.6 * canvas.pt());
  if (raster) cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (int b = 0; b <= kNan; ++b) {
    const Index first = count[static_cast<std::size_t>(b)];
    const Index last = count[static_cast<std::size_t>(b) + 1];
    if (first == last) continue;
    for (Index k = first; k < last; ++k) add_cell(order[static_cast<std::size_t>(k)]);
    canvas.set_colour(b == kNan ? map.nan_colour() : map.entry(b));
    if (raster) {
      cairo_fill(cr);
    } else {
      cairo_fill_preserve(cr);
      cairo_set_line_width(cr, seam_px);
      cairo_stroke(cr);
    }
  }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  if (style.show_edges) {
    for (Index c = 0; c < n; ++c) add_cell(c);
    canvas.set_colour(style.edge_colour);
    canvas.set_line_width_pt(style.edge_width_pt);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

double colorbar_label_width(Canvas& canvas, const ColorRange& range) {
  const std::vector<double> ticks = nice_ticks({range.lo, range.hi}, 6);
  const TickFormat tf = tick_format(ticks);
  const TextStyle ts = canvas.font(1.0);
  double w = 0.0;
  for (double t : ticks) w = std::max(w, canvas.text_width(tf.format(t), ts));
  return 3.5 * canvas.pt() + 2.5 * canvas.pt() + w + 6.0 * canvas.pt() +
         canvas.text_height(canvas.font(1.1)) * 1.4;
}

void draw_colorbar(Canvas& canvas, const PixelRect& bar, const ColorMap& map,
                   const ColorRange& range, const std::string& label, const std::string& unit) {
  cairo_t* cr = canvas.cr();
  const int n = ColorMap::kEntries;
  if (canvas.options().format == ImageFormat::png) cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  // Entry i covers [i/n, (i+1)/n] of the bar's height, from the bottom; a small overlap avoids
  // seams between strips.
  for (int i = 0; i < n; ++i) {
    const double y0 = bar.bottom() - bar.h * (i + 1) / n;
    const double y1 = bar.bottom() - bar.h * i / n;
    cairo_rectangle(cr, bar.x, y0 - (i + 1 < n ? 0.5 : 0.0), bar.w,
                    y1 - y0 + (i + 1 < n ? 0.5 : 0.0));
    canvas.set_colour(map.entry(i));
    cairo_fill(cr);
  }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  canvas.set_colour(kAxisColour);
  canvas.set_line_width_pt(0.6);
  cairo_rectangle(cr, bar.x, bar.y, bar.w, bar.h);
  cairo_stroke(cr);

  const double pt = canvas.pt();
  const bool degenerate = !(range.hi > range.lo);
  const std::vector<double> ticks =
      degenerate ? std::vector<double>{range.lo} : nice_ticks({range.lo, range.hi}, 6);
  const TickFormat tf = tick_format(ticks);
  TextStyle ts = canvas.font(1.0);
  ts.v = VAlign::middle;
  double widest = 0.0;
  for (double t : ticks) {
    const double y = degenerate ? bar.y + 0.5 * bar.h
                                : bar.bottom() - bar.h * (t - range.lo) / (range.hi - range.lo);
    canvas.set_colour(kAxisColour);
    cairo_move_to(cr, bar.right(), y);
    cairo_line_to(cr, bar.right() + 3.5 * pt, y);
    cairo_stroke(cr);
    const std::string s = tf.format(t);
    widest = std::max(widest, canvas.text_width(s, ts));
    canvas.text(bar.right() + 6.0 * pt, y, s, ts);
  }
  TextStyle ls = canvas.font(1.1);
  ls.h = HAlign::centre;
  ls.v = VAlign::top;
  ls.angle_deg = 90.0;
  canvas.text(bar.right() + 6.0 * pt + widest + 5.0 * pt, bar.y + 0.5 * bar.h,
              axis_label(label, unit, tf.factor), ls);
}

}  // namespace frazil::render
