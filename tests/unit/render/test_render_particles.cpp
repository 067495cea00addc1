// Particles and the contact-force network read back from their PNG: a particle appears at the
// pixel its position maps to (found from the frame drawn in the image), to scale; a segment's
// stroke width is proportional to its force.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "png_probe.hpp"
#include "render/map_figure.hpp"

namespace frazil::render {
namespace {

using testing::PngProbe;

bool is_dark(const Rgb& c) {
  return c.r + c.g + c.b < 1.2;
}

// The frame line's pixel rows/columns, found by scanning from inside the frame outwards.
struct MeasuredFrame {
  double left, right, top, bottom;
};
MeasuredFrame measure_frame(const PngProbe& png, int x_inside, int y_inside) {
  MeasuredFrame m{};
  int x = x_inside;
  while (x > 0 && !is_dark(png.rgb(x, y_inside))) --x;
  m.left = x + 0.5;
  x = x_inside;
  while (x < png.width() - 1 && !is_dark(png.rgb(x, y_inside))) ++x;
  m.right = x + 0.5;
  int y = y_inside;
  while (y > 0 && !is_dark(png.rgb(x_inside, y))) --y;
  m.top = y + 0.5;
  y = y_inside;
  while (y < png.height() - 1 && !is_dark(png.rgb(x_inside, y))) ++y;
  m.bottom = y + 0.5;
  return m;
}

TEST(Particles, ParticleAppearsAtItsPixelToScale) {
  ParticleSet p;
  p.centre = {{0.0030, 0.0070}};
  p.radius = {0.0005};
  MapFigure fig;
  fig.title = "One particle";
  fig.x_range = Range{0.0, 0.01};
  fig.y_range = Range{0.0, 0.01};
  fig.particles = &p;
  fig.particle_style.fill = Rgb{1.0, 0.0, 0.0};
  fig.particle_style.edge_width_pt = 0.0;
  const auto path = testing::output_dir() / "one_particle.png";
  FigureOptions o;
  o.width_px = 600;
  const MapLayout layout = render_map(path, fig, o);
  PngProbe png(path);

  // Where the image's frame is (independent of the layout the code reports).
  const PixelRect& fr = layout.axes.frame();
  const MeasuredFrame m =
      measure_frame(png, static_cast<int>(fr.x + 0.8 * fr.w), static_cast<int>(fr.y + 0.8 * fr.h));
  EXPECT_NEAR(m.left, fr.x, 1.0);
  EXPECT_NEAR(m.right, fr.right(), 1.0);
  EXPECT_NEAR(m.top, fr.y, 1.0);
  EXPECT_NEAR(m.bottom, fr.bottom(), 1.0);
  // To scale: the square domain is a square frame.
  EXPECT_NEAR(m.right - m.left, m.bottom - m.top, 1.5);

  // Expected centre from the measured frame: x from the left edge, y up from the bottom edge.
  const double sx = (m.right - m.left) / 0.01;
  const double ex = m.left + 0.0030 * sx;
  const double ey = m.bottom - 0.0070 * sx;
  // Red pixels: centroid and area.
  double sum_x = 0.0, sum_y = 0.0, area = 0.0;
  for (int y = 0; y < png.height(); ++y) {
    for (int x = 0; x < png.width(); ++x) {
      const Rgb c = png.rgb(x, y);
      const double w = std::clamp(c.r - 0.5 * (c.g + c.b), 0.0, 1.0);  // red coverage
      if (c.r > 0.9 && c.g < 0.9) {
        sum_x += w * (x + 0.5);
        sum_y += w * (y + 0.5);
        area += w;
      }
    }
  }
  ASSERT_GT(area, 0.0);
  EXPECT_NEAR(sum_x / area, ex, 1.0);
  EXPECT_NEAR(sum_y / area, ey, 1.0);
  const double r_px = 0.0005 * sx;
  EXPECT_NEAR(area, std::numbers::pi * r_px * r_px, 0.06 * std::numbers::pi * r_px * r_px);
  // The centre pixel is the fill colour; outside the disk is background.
  const Rgb centre = png.rgb(ex, ey);
  EXPECT_GT(centre.r, 0.98);
  EXPECT_LT(centre.g, 0.02);
  EXPECT_GT(png.rgb(ex + 1.5 * r_px, ey).g, 0.98);
}

// Sum of segment coverage down a pixel column: for an opaque colour over white, coverage is
// (1 - g) / (1 - g_colour) per pixel; the sum is the stroke width in pixels.
double stroke_width(const PngProbe& png, int x, int y0, int y1, const Rgb& colour) {
  double w = 0.0;
  for (int y = y0; y <= y1; ++y) w += (1.0 - png.rgb(x, y).g) / (1.0 - colour.g);
  return w;
}

TEST(ForceNetwork, SegmentWidthScalesWithForce) {
  ForceNetwork net;
  net.a = {{0.001, 0.003}, {0.001, 0.007}};
  net.b = {{0.009, 0.003}, {0.009, 0.007}};
  net.force = {1.0e-4, 3.0e-4};
  MapFigure fig;
  fig.title = "Two contacts";
  fig.x_range = Range{0.0, 0.01};
  fig.y_range = Range{0.0, 0.01};
  fig.network = &net;
  fig.network_style.max_width_pt = 6.0;
  fig.legend_corner = Corner::bottom_right;
  const auto path = testing::output_dir() / "two_contacts.png";
  FigureOptions o;
  o.width_px = 600;
  const MapLayout layout = render_map(path, fig, o);
  PngProbe png(path);
  const Axes& ax = layout.axes;
  const int x = static_cast<int>(ax.px(0.003));
  const Rgb col = fig.network_style.colour;
  // Each segment: integrate across +-1 mm (well beyond its width, clear of the other one).
  const double w_weak =
      stroke_width(png, x, static_cast<int>(ax.py(0.004)), static_cast<int>(ax.py(0.002)), col);
  const double w_strong =
      stroke_width(png, x, static_cast<int>(ax.py(0.008)), static_cast<int>(ax.py(0.006)), col);
  const double px_per_pt = o.dpi / 72.0;
  // The strongest force gets the maximum width, the other one a third of it.
  EXPECT_NEAR(w_strong, 6.0 * px_per_pt, 0.3);
  EXPECT_NEAR(w_weak, 2.0 * px_per_pt, 0.3);
  EXPECT_NEAR(w_strong / w_weak, 3.0, 0.15);
}

TEST(Particles, DrawnOverAFieldAndColouredByValue) {
  // A constant field under two particles coloured by value: the particle pixels take the map's
  // end colours (values at the ends of the particle range), the rest keeps the field colour.
  const Polygons2D mesh = testing::triangle_mesh(0.01, 0.01, 10, 10);
  const std::vector<double> alpha(static_cast<std::size_t>(mesh.n_cells()), 0.3);
  ParticleSet p;
  p.centre = {{0.0025, 0.005}, {0.0075, 0.005}};
  p.radius = {0.001, 0.001};
  p.value = {1.0, 2.0};
  MapFigure fig;
  fig.title = "Particles over a field";
  fig.mesh = &mesh;
  fig.values = alpha;
  fig.field.colormap = "coolwarm";
  fig.particles = &p;
  fig.particle_style.edge_width_pt = 0.0;
  const auto path = testing::output_dir() / "particles_over_field.png";
  FigureOptions o;
  o.width_px = 500;
  const MapLayout layout = render_map(path, fig, o);
  PngProbe png(path);
  const Axes& ax = layout.axes;
  const ColorMap viridis = ColorMap::viridis();
  const ColorMap coolwarm = ColorMap::coolwarm();
  EXPECT_LT(testing::colour_distance(png.rgb(ax.px(0.0025), ax.py(0.005)), viridis.colour(0.0)),
            0.01);
  EXPECT_LT(testing::colour_distance(png.rgb(ax.px(0.0075), ax.py(0.005)), viridis.colour(1.0)),
            0.01);
  // Between the particles and in the corners: the field (constant: middle of its map).
  for (const auto& q :
       {std::array<double, 2>{0.005, 0.005}, std::array<double, 2>{0.0015, 0.0085}}) {
    EXPECT_LT(testing::colour_distance(png.rgb(ax.px(q[0]), ax.py(q[1])), coolwarm.colour(0.5)),
              0.01);
  }
}

TEST(ForceNetwork, NegativeForceIsAnInputError) {
  ForceNetwork net;
  net.a = {{0.0, 0.0}};
  net.b = {{1.0, 0.0}};
  net.force = {-1.0};
  EXPECT_THROW(net.validate(), InputError);
  ParticleSet p;
  p.centre = {{0.0, 0.0}};
  p.radius = {};
  EXPECT_THROW(p.validate(), InputError);
}

}  // namespace
}  // namespace frazil::render
