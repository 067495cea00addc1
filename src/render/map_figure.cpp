#include "render/map_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace frazil::render {

namespace {

struct Domain {
  Range x, y;
};

Domain domain_of(const MapFigure& fig) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Domain d{{kInf, -kInf}, {kInf, -kInf}};
  const auto grow = [&](double x0, double x1, double y0, double y1) {
    d.x.lo = std::min(d.x.lo, x0);
    d.x.hi = std::max(d.x.hi, x1);
    d.y.lo = std::min(d.y.lo, y0);
    d.y.hi = std::max(d.y.hi, y1);
  };
  if (fig.mesh && fig.mesh->n_cells() > 0) {
    const Range bx = fig.mesh->x_bounds();
    const Range by = fig.mesh->y_bounds();
    grow(bx.lo, bx.hi, by.lo, by.hi);
  } else if (fig.particles && fig.particles->size() > 0) {
    for (std::size_t i = 0; i < fig.particles->size(); ++i) {
      const auto& c = fig.particles->centre[i];
      const double r = fig.particles->radius[i];
      grow(c[0] - r, c[0] + r, c[1] - r, c[1] + r);
    }
  } else if (fig.network && fig.network->size() > 0) {
    for (std::size_t i = 0; i < fig.network->size(); ++i) {
      for (const auto& p : {fig.network->a[i], fig.network->b[i]}) grow(p[0], p[0], p[1], p[1]);
    }
  }
  if (d.x.lo > d.x.hi) d = {{0.0, 1.0}, {0.0, 1.0}};
  if (fig.x_range) d.x = *fig.x_range;
  if (fig.y_range) d.y = *fig.y_range;
  d.x = padded_if_degenerate(d.x);
  d.y = padded_if_degenerate(d.y);
  return d;
}

bool has_field(const MapFigure& fig) {
  return fig.mesh != nullptr;
}
bool has_particle_colours(const MapFigure& fig) {
  return !has_field(fig) && fig.particles && !fig.particles->value.empty();
}

struct Margins {
  double left, right, top, bottom;
};

std::optional<ColorRange> colour_range_of(const MapFigure& fig) {
  if (has_field(fig)) return field_range(fig.values, fig.field);
  if (has_particle_colours(fig)) return particle_range(*fig.particles, fig.particle_style);
  return std::nullopt;
}

Margins margins_of(Canvas& canvas, const MapFigure& fig, const Domain& d) {
  const double pt = canvas.pt();
  const TextStyle ts = canvas.font(1.0);
  const std::vector<double> yt = nice_ticks(d.y, 6);
  const TickFormat yf = tick_format(yt);
  double widest = 0.0;
  for (double t : yt) widest = std::max(widest, canvas.text_width(yf.format(t), ts));
  Margins m{};
  m.left = 6.0 * pt + widest + 5.0 * pt + 1.6 * canvas.text_height(canvas.font(1.1)) + 6.0 * pt;
  m.top = 2.6 * canvas.text_height(canvas.font(1.25)) + 6.0 * pt;
  m.bottom = 6.0 * pt + 2.0 * canvas.text_height(ts) + 1.6 * canvas.text_height(canvas.font(1.1)) +
             8.0 * pt;
  // Room for half of the last x tick label, which is centred on the frame's right edge.
  const std::vector<double> xt = nice_ticks(d.x, 8);
  const TickFormat xf = tick_format(xt);
  m.right = std::max(10.0 * pt, 0.5 * canvas.text_width(xf.format(xt.back()), ts) + 4.0 * pt);
  if (const auto range = colour_range_of(fig)) {
    m.right = 8.0 * pt + 9.0 * pt + colorbar_label_width(canvas, *range) + 6.0 * pt;
  }
  return m;
}

// A PNG canvas used only to measure text; it is never written.
struct Measure {
  explicit Measure(const FigureOptions& options) : canvas("/dev/null/unused", fix(options)) {}
  static FigureOptions fix(FigureOptions o) {
    o.format = ImageFormat::png;
    o.height_px = 64;
    return o;
  }
  Canvas canvas;
};

// Width and height of a map cell of at most `width` pixels: the frame keeps the domain's aspect
// ratio, its height is capped at 1.1 * width, and a capped (tall) map gets a narrower cell.
std::pair<double, double> map_cell_size(Canvas& canvas, const MapFigure& fig, double width) {
  const Domain d = domain_of(fig);
  const Margins m = margins_of(canvas, fig, d);
  double frame_w = std::max(16.0, width - m.left - m.right);
  const double ratio = d.y.span() / d.x.span();
  double frame_h = frame_w * ratio;
  if (frame_h > 1.1 * width) {
    frame_h = 1.1 * width;
    frame_w = frame_h / ratio;
  }
  // The title line must fit in the cell, with a margin of 5 pt each side.
  const double title_w = title_width(canvas, fig.title, fig.time) + 10.0 * canvas.pt();
  const double cell_w = std::min(width, std::max(m.left + frame_w + m.right, title_w));
  return {cell_w, m.top + frame_h + m.bottom};
}

double map_cell_height(Canvas& canvas, const MapFigure& fig, double width) {
  return map_cell_size(canvas, fig, width).second;
}

}  // namespace

MapLayout draw_map(Canvas& canvas, const PixelRect& cell, const MapFigure& fig) {
  const Domain d = domain_of(fig);
  const Margins m = margins_of(canvas, fig, d);
  const PixelRect available{cell.x + m.left, cell.y + m.top,
                            std::max(16.0, cell.w - m.left - m.right),
                            std::max(16.0, cell.h - m.top - m.bottom)};
  MapLayout layout;
  layout.axes = Axes::equal_aspect(available, d.x, d.y);
  const Axes& axes = layout.axes;
  layout.colour_range = colour_range_of(fig);

  if (has_field(fig)) {
    const ColorMap map = ColorMap::by_name(fig.field.colormap);
    draw_field(canvas, axes, *fig.mesh, fig.values, map, *layout.colour_range, fig.field);
  }
  if (fig.particles) {
    const ColorMap map = ColorMap::by_name(fig.particle_style.colormap);
    const ColorRange range = fig.particles->value.empty()
                                 ? ColorRange{}
                                 : particle_range(*fig.particles, fig.particle_style);
    draw_particles(canvas, axes, *fig.particles, fig.particle_style, map, range);
  }
  double f_scale = 1.0;
  if (fig.network) {
    f_scale = network_force_scale(*fig.network, fig.network_style);
    draw_force_network(canvas, axes, *fig.network, fig.network_style, f_scale);
  }

  AxisStyle as;
  as.x_label = fig.x_label;
  as.x_unit = fig.length_unit;
  as.y_label = fig.y_label;
  as.y_unit = fig.length_unit;
  as.max_ticks_x = 8;
  as.max_ticks_y = 6;
  draw_axes(canvas, axes, as);
  draw_title(canvas, axes.frame(), fig.title, fig.time, &cell);

  if (layout.colour_range) {
    const double pt = canvas.pt();
    const PixelRect& f = axes.frame();
    const PixelRect bar{f.right() + 8.0 * pt, f.y, 9.0 * pt, f.h};
    layout.colorbar = bar;
    if (has_field(fig)) {
      draw_colorbar(canvas, bar, ColorMap::by_name(fig.field.colormap), *layout.colour_range,
                    fig.field.quantity, fig.field.unit);
    } else {
      draw_colorbar(canvas, bar, ColorMap::by_name(fig.particle_style.colormap),
                    *layout.colour_range, fig.particle_style.quantity, fig.particle_style.unit);
    }
  }
  if (fig.network && fig.network->size() > 0) {
    const std::vector<LegendEntry> entries = force_legend(f_scale, fig.network_style);
    Corner corner = Corner::top_right;
    if (fig.legend_corner) {
      corner = *fig.legend_corner;
    } else {
      std::vector<std::array<double, 2>> pts;
      if (fig.particles) {
        for (const auto& c : fig.particles->centre) pts.push_back({axes.px(c[0]), axes.py(c[1])});
      }
      for (std::size_t i = 0; i < fig.network->size(); ++i) {
        for (double w : {0.0, 0.5, 1.0}) {
          const auto& a = fig.network->a[i];
          const auto& b = fig.network->b[i];
          pts.push_back({axes.px(a[0] + w * (b[0] - a[0])), axes.py(a[1] + w * (b[1] - a[1]))});
        }
      }
      corner = least_covered_corner(canvas, axes.frame(), entries, pts, "Contact force");
    }
    draw_legend(canvas, axes.frame(), entries, corner, "Contact force");
  }
  return layout;
}

int map_height_px(const MapFigure& figure, int width_px, const FigureOptions& options) {
  Measure measure(options);
  return static_cast<int>(std::ceil(map_cell_height(measure.canvas, figure, width_px)));
}

MapLayout render_map(const std::filesystem::path& path, const MapFigure& figure,
                     const FigureOptions& options) {
  options.validate();
  FigureOptions o = options;
  if (o.height_px == 0) {
    Measure measure(options);
    const auto [w, h] = map_cell_size(measure.canvas, figure, o.width_px);
    o.width_px = std::max(64, static_cast<int>(std::ceil(w)));
    o.height_px = std::max(64, static_cast<int>(std::ceil(h)));
  }
  Canvas canvas(path, o);
  MapLayout layout = draw_map(canvas, {0.0, 0.0, canvas.width(), canvas.height()}, figure);
  canvas.finish();
  return layout;
}

std::vector<MapLayout> render_map_panel(const std::filesystem::path& path,
                                        std::span<const MapFigure> figures, int columns,
                                        const FigureOptions& options) {
  options.validate();
  if (columns < 1)
    throw InputError("map panel: columns = " + std::to_string(columns) + " (need >= 1)");
  if (figures.empty()) throw InputError("map panel: no maps to draw");
  const std::size_t cols = static_cast<std::size_t>(columns);
  const std::size_t rows = (figures.size() + cols - 1) / cols;
  const double cell_w = static_cast<double>(options.width_px) / static_cast<double>(cols);
  FigureOptions o = options;
  double cell_h = 0.0;
  if (o.height_px == 0) {
    Measure measure(options);
    for (const auto& f : figures)
      cell_h = std::max(cell_h, map_cell_height(measure.canvas, f, cell_w));
    o.height_px = std::max(64, static_cast<int>(std::ceil(cell_h * static_cast<double>(rows))));
  }
  cell_h = static_cast<double>(o.height_px) / static_cast<double>(rows);
  Canvas canvas(path, o);
  std::vector<MapLayout> layouts;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const PixelRect cell{cell_w * static_cast<double>(i % cols),
                         cell_h * static_cast<double>(i / cols), cell_w, cell_h};
    layouts.push_back(draw_map(canvas, cell, figures[i]));
  }
  canvas.finish();
  return layouts;
}

}  // namespace frazil::render
