#include "render/legend.hpp"

#include <cairo.h>

#include <algorithm>

namespace frazil::render {

namespace {

struct LegendMetrics {
  double pad, sample, row_h;
  PixelRect box;
};

LegendMetrics legend_metrics(Canvas& canvas, const PixelRect& frame,
                             const std::vector<LegendEntry>& entries, Corner corner,
                             const std::string& heading) {
  const double pt = canvas.pt();
  const TextStyle ts = canvas.font(1.0);
  LegendMetrics m{};
  m.pad = 4.0 * pt;
  m.sample = 18.0 * pt;
  double text_w = heading.empty() ? 0.0 : canvas.text_width(heading, ts);
  double max_symbol = 0.0;
  for (const auto& e : entries) {
    text_w = std::max(text_w, m.sample + 4.0 * pt + canvas.text_width(e.label, ts));
    max_symbol = std::max(max_symbol, e.width_pt * pt);
  }
  m.row_h = std::max(canvas.text_height(ts) * 1.9, max_symbol + 2.0 * pt);
  const double n_rows = static_cast<double>(entries.size()) + (heading.empty() ? 0.0 : 1.0);
  m.box = {0.0, 0.0, text_w + 2.0 * m.pad, n_rows * m.row_h + 2.0 * m.pad - 0.3 * m.row_h};
  const double margin = 6.0 * pt;
  const bool left = corner == Corner::top_left || corner == Corner::bottom_left;
  const bool top = corner == Corner::top_left || corner == Corner::top_right;
  m.box.x = left ? frame.x + margin : frame.right() - margin - m.box.w;
  m.box.y = top ? frame.y + margin : frame.bottom() - margin - m.box.h;
  return m;
}

}  // namespace

PixelRect legend_box(Canvas& canvas, const PixelRect& frame,
                     const std::vector<LegendEntry>& entries, Corner corner,
                     const std::string& heading) {
  return legend_metrics(canvas, frame, entries, corner, heading).box;
}

Corner least_covered_corner(Canvas& canvas, const PixelRect& frame,
                            const std::vector<LegendEntry>& entries,
                            const std::vector<std::array<double, 2>>& points,
                            const std::string& heading) {
  Corner best = Corner::top_right;
  std::size_t best_count = static_cast<std::size_t>(-1);
  for (Corner c :
       {Corner::top_right, Corner::top_left, Corner::bottom_right, Corner::bottom_left}) {
    const PixelRect b = legend_box(canvas, frame, entries, c, heading);
    std::size_t n = 0;
    for (const auto& p : points) {
      n += p[0] >= b.x && p[0] <= b.right() && p[1] >= b.y && p[1] <= b.bottom();
    }
    if (n < best_count) {
      best_count = n;
      best = c;
    }
  }
  return best;
}

PixelRect draw_legend(Canvas& canvas, const PixelRect& frame,
                      const std::vector<LegendEntry>& entries, Corner corner,
                      const std::string& heading) {
  if (entries.empty()) return {};
  cairo_t* cr = canvas.cr();
  const double pt = canvas.pt();
  const TextStyle ts = canvas.font(1.0);
  const LegendMetrics lm = legend_metrics(canvas, frame, entries, corner, heading);
  const double pad = lm.pad;
  const double sample = lm.sample;
  const double row_h = lm.row_h;
  const PixelRect box = lm.box;

  cairo_rectangle(cr, box.x, box.y, box.w, box.h);
  canvas.set_colour(kWhite, 0.9);
  cairo_fill_preserve(cr);
  canvas.set_colour(Rgb{0.7, 0.7, 0.7});
  canvas.set_line_width_pt(0.5);
  cairo_stroke(cr);

  double y = box.y + pad + 0.35 * row_h;
  TextStyle label = ts;
  label.v = VAlign::middle;
  if (!heading.empty()) {
    canvas.text(box.x + pad, y, heading, label);
    y += row_h;
  }
  for (const auto& e : entries) {
    const double x0 = box.x + pad;
    canvas.set_colour(e.colour);
    switch (e.symbol) {
      case LegendSymbol::line:
      case LegendSymbol::bar: {
        cairo_set_line_cap(
            cr, e.symbol == LegendSymbol::bar ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
        canvas.set_line_width_pt(e.width_pt);
        if (e.dashed) {
          const double dash[] = {4.0 * pt, 2.5 * pt};
          cairo_set_dash(cr, dash, 2, 0.0);
        }
        cairo_move_to(cr, x0, y);
        cairo_line_to(cr, x0 + sample, y);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0.0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        break;
      }
      case LegendSymbol::disk:
        cairo_arc(cr, x0 + 0.5 * sample, y, 0.5 * e.width_pt * pt, 0.0, 6.283185307179586);
        cairo_fill_preserve(cr);
        canvas.set_colour(kAxisColour);
        canvas.set_line_width_pt(0.3);
        cairo_stroke(cr);
        break;
    }
    canvas.text(x0 + sample + 4.0 * pt, y, e.label, label);
    y += row_h;
  }
  return box;
}

}  // namespace frazil::render
