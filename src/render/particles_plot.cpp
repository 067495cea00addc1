#include "render/particles_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace frazil::render {

void ParticleSet::validate() const {
  if (radius.size() != centre.size()) {
    throw InputError("particles: " + std::to_string(centre.size()) + " centres but " +
                     std::to_string(radius.size()) + " radii");
  }
  if (!value.empty() && value.size() != centre.size()) {
    throw InputError("particles: " + std::to_string(value.size()) + " values for " +
                     std::to_string(centre.size()) + " particles");
  }
  for (std::size_t i = 0; i < radius.size(); ++i) {
    if (!(radius[i] >= 0.0) || !std::isfinite(radius[i])) {
      throw InputError("particles: radius of particle " + std::to_string(i) + " is " +
                       std::to_string(radius[i]) + " (need a finite value >= 0)");
    }
  }
}

void ForceNetwork::validate() const {
  if (a.size() != force.size() || b.size() != force.size()) {
    throw InputError("force network: " + std::to_string(a.size()) + "/" + std::to_string(b.size()) +
                     " segment ends for " + std::to_string(force.size()) + " forces");
  }
  for (std::size_t i = 0; i < force.size(); ++i) {
    if (!(force[i] >= 0.0) || !std::isfinite(force[i])) {
      throw InputError("force network: force of contact " + std::to_string(i) + " is " +
                       std::to_string(force[i]) + " (need a finite value >= 0)");
    }
  }
}

ColorRange particle_range(const ParticleSet& particles, const ParticleStyle& style) {
  ColorRange r = data_range(particles.value);
  if (style.vmin) r.lo = *style.vmin;
  if (style.vmax) r.hi = *style.vmax;
  if ((style.vmin || style.vmax) && !(r.hi > r.lo)) {
    throw InputError("particles: colour range [" + std::to_string(r.lo) + ", " +
                     std::to_string(r.hi) + "] is empty (need vmin < vmax)");
  }
  return r;
}

void draw_particles(Canvas& canvas, const Axes& axes, const ParticleSet& particles,
                    const ParticleStyle& style, const ColorMap& map, const ColorRange& range) {
  particles.validate();
  cairo_t* cr = canvas.cr();
  const PixelRect& f = axes.frame();
  cairo_save(cr);
  cairo_rectangle(cr, f.x, f.y, f.w, f.h);
  cairo_clip(cr);
  const bool coloured = !particles.value.empty();
  const double two_pi = 2.0 * std::numbers::pi;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double x = axes.px(particles.centre[i][0]);
    const double y = axes.py(particles.centre[i][1]);
    const double r = particles.radius[i] * axes.scale_x();
    cairo_new_sub_path(cr);
    cairo_arc(cr, x, y, r, 0.0, two_pi);
    canvas.set_colour(coloured ? map.colour(particles.value[i], range) : style.fill, style.alpha);
    if (style.edge_width_pt > 0.0) {
      cairo_fill_preserve(cr);
      canvas.set_colour(style.edge, style.alpha);
      cairo_set_line_width(cr, std::min(style.edge_width_pt * canvas.pt(), 0.3 * r));
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
}

double network_force_scale(const ForceNetwork& network, const NetworkStyle& style) {
  if (style.force_scale) {
    if (!(*style.force_scale > 0.0)) {
      throw InputError("force network: force_scale = " + std::to_string(*style.force_scale) +
                       " (need > 0)");
    }
    return *style.force_scale;
  }
  double m = 0.0;
  for (double f : network.force) m = std::max(m, f);
  return m > 0.0 ? m : 1.0;
}

double segment_width_px(const Canvas& canvas, double f, double f_scale, const NetworkStyle& style) {
  return style.max_width_pt * canvas.pt() * f / f_scale;
}

void draw_force_network(Canvas& canvas, const Axes& axes, const ForceNetwork& network,
                        const NetworkStyle& style, double f_scale) {
  network.validate();
  if (!(style.max_width_pt > 0.0 && style.max_width_pt <= 50.0)) {
    throw InputError("force network: max_width_pt = " + std::to_string(style.max_width_pt) +
                     " is outside (0, 50]");
  }
  cairo_t* cr = canvas.cr();
  const PixelRect& fr = axes.frame();
  cairo_save(cr);
  cairo_rectangle(cr, fr.x, fr.y, fr.w, fr.h);
  cairo_clip(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  canvas.set_colour(style.colour);
  // Weakest first so that strong chains are drawn on top.
  std::vector<std::size_t> order(network.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return network.force[i] < network.force[j]; });
  for (std::size_t i : order) {
    const double f = network.force[i];
    if (f <= 0.0 || f < style.min_fraction * f_scale) continue;
    cairo_set_line_width(cr, segment_width_px(canvas, f, f_scale, style));
    cairo_move_to(cr, axes.px(network.a[i][0]), axes.py(network.a[i][1]));
    cairo_line_to(cr, axes.px(network.b[i][0]), axes.py(network.b[i][1]));
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

std::vector<LegendEntry> force_legend(double f_scale, const NetworkStyle& style) {
  std::vector<double> ticks = nice_ticks({0.0, f_scale}, 4);
  ticks.erase(std::remove_if(ticks.begin(), ticks.end(), [](double t) { return t <= 0.0; }),
              ticks.end());
  if (ticks.empty()) ticks.push_back(f_scale);
  const TickFormat tf = tick_format(ticks);
  std::vector<LegendEntry> entries;
  for (double t : ticks) {
    LegendEntry e;
    e.label = tf.format(t) + (tf.factor.empty() ? "" : " " + tf.factor) + " " + style.unit;
    e.colour = style.colour;
    e.symbol = LegendSymbol::bar;
    e.width_pt = style.max_width_pt * t / f_scale;
    entries.push_back(e);
  }
  return entries;
}

}  // namespace frazil::render
