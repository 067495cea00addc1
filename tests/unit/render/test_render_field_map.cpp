// Field maps read back from their PNG: a linear field renders monotonically in colour-map
// order, a constant field renders one colour, the colour bar ends are the map's ends.

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "png_probe.hpp"
#include "render/map_figure.hpp"

namespace frazil::render {
namespace {

using testing::PngProbe;

constexpr double kLx = 0.10;  // the paper's pipe segment: 10 cm by 2.5 cm
constexpr double kLy = 0.025;

MapFigure field_figure(const Polygons2D& mesh, const std::vector<double>& values) {
  MapFigure fig;
  fig.title = "Linear field";
  fig.time = 0.5;
  fig.mesh = &mesh;
  fig.values = values;
  fig.field.quantity = std::string("Field f");
  fig.field.unit = std::string("-");
  return fig;
}

TEST(FieldMap, LinearFieldColoursIncreaseAcrossTheImage) {
  const Polygons2D mesh = testing::triangle_mesh(kLx, kLy, 40, 10);
  std::vector<double> f;
  for (const auto& c : testing::centroids(mesh)) f.push_back(3.0 + 20.0 * c[0]);  // f = 3 + 20 x
  const auto path = testing::output_dir() / "linear_field.png";
  FigureOptions o;
  o.width_px = 900;
  const MapLayout layout = render_map(path, field_figure(mesh, f), o);
  ASSERT_TRUE(std::filesystem::exists(path));

  PngProbe png(path);
  const ColorMap map = ColorMap::viridis();
  const Axes& ax = layout.axes;
  // Sample a row at y = 0.45 Ly (inside a row of cells, off the grid lines) every 3 pixels.
  const double y_row = ax.py(0.45 * kLy);
  double previous = -1.0;
  double first = -1.0;
  double last = -1.0;
  for (double x = ax.frame().x + 2; x < ax.frame().right() - 2; x += 3) {
    double distance = 1.0;
    const double t = map.parameter_of(png.rgb(x, y_row), &distance);
    // Interior pixels are exact map entries (up to 8-bit rounding) or a blend at a cell edge.
    if (distance > 0.02) continue;
    if (first < 0) first = t;
    EXPECT_GE(t, previous - 1.5 / ColorMap::kEntries) << "at x = " << x;
    previous = std::max(previous, t);
    last = t;
  }
  // The field spans the whole map: left end near 0, right end near 1.
  EXPECT_LT(first, 0.05);
  EXPECT_GT(last, 0.95);
  // And the parameter is the field's normalised value where the axes say: at x = L/2, the cell
  // values are 3 + 20 x for the centroid, within one cell width of x.
  const ColorRange r = *layout.colour_range;
  const double t_mid = map.parameter_of(png.rgb(ax.px(0.5 * kLx) + 0.5, y_row));
  const double v_mid = r.lo + t_mid * (r.hi - r.lo);
  EXPECT_NEAR(v_mid, 3.0 + 20.0 * 0.5 * kLx, 20.0 * kLx / 40.0 + (r.hi - r.lo) / 256.0);
}

TEST(FieldMap, ConstantFieldRendersOneColour) {
  const Polygons2D mesh = testing::triangle_mesh(kLx, kLy, 30, 8);
  const std::vector<double> f(static_cast<std::size_t>(mesh.n_cells()), 0.42);
  const auto path = testing::output_dir() / "constant_field.png";
  FigureOptions o;
  o.width_px = 800;
  const MapLayout layout = render_map(path, field_figure(mesh, f), o);
  PngProbe png(path);
  const PixelRect& fr = layout.axes.frame();
  const std::uint32_t ref =
      png.argb(static_cast<int>(fr.x + fr.w / 2), static_cast<int>(fr.y + fr.h / 2));
  int checked = 0;
  for (int y = static_cast<int>(fr.y) + 3; y < static_cast<int>(fr.bottom()) - 3; y += 2) {
    for (int x = static_cast<int>(fr.x) + 3; x < static_cast<int>(fr.right()) - 3; x += 2) {
      ASSERT_EQ(png.argb(x, y), ref) << "pixel (" << x << ", " << y << ")";
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  // The colour is the middle of the map (a constant field sits at t = 0.5 of its range).
  EXPECT_LT(testing::colour_distance(png.rgb(fr.x + fr.w / 2, fr.y + fr.h / 2),
                                     ColorMap::viridis().colour(0.5)),
            0.01);
}

TEST(FieldMap, ColourBarEndsAreTheMapEnds) {
  const Polygons2D mesh = testing::triangle_mesh(kLx, kLy, 20, 5);
  std::vector<double> f;
  for (const auto& c : testing::centroids(mesh)) f.push_back(c[1] - 0.5 * kLy);  // signed
  for (const char* name : {"viridis", "coolwarm"}) {
    MapFigure fig = field_figure(mesh, f);
    fig.field.colormap = name;
    fig.field.symmetric = true;
    std::string file = "colorbar_";
    file += name;
    file += ".png";
    const auto path = testing::output_dir() / file;
    FigureOptions o;
    o.width_px = 800;
    const MapLayout layout = render_map(path, fig, o);
    ASSERT_TRUE(layout.colorbar.has_value());
    PngProbe png(path);
    const PixelRect& bar = *layout.colorbar;
    const ColorMap map = ColorMap::by_name(name);
    // One map entry is bar.h / 256 < 1 px tall, so the outermost pixel rows inside the frame
    // line (2 px from the ends) must show entries within 3.5 px of the ends: t near 0 at the
    // bottom, near 1 at the top, and exactly a map colour (no blend with anything else).
    const double xc = bar.x + bar.w / 2;
    const double tol = 3.5 / bar.h + 1.0 / ColorMap::kEntries;
    double d_lo = 1.0;
    double d_hi = 1.0;
    const double t_lo = map.parameter_of(png.rgb(xc, bar.bottom() - 2.0), &d_lo);
    const double t_hi = map.parameter_of(png.rgb(xc, bar.y + 2.0), &d_hi);
    EXPECT_LT(t_lo, tol) << name;
    EXPECT_GT(t_hi, 1.0 - tol) << name;
    EXPECT_LT(d_lo, 0.01) << name;
    EXPECT_LT(d_hi, 0.01) << name;
    // The bar is ordered: parameter increases from bottom to top.
    double previous = -1.0;
    for (double y = bar.bottom() - 2.0; y > bar.y + 2.0; y -= 1.0) {
      const double t = map.parameter_of(png.rgb(xc, y));
      EXPECT_GE(t, previous) << name << " at y = " << y;
      previous = t;
    }
    // Symmetric range: zero is in the middle of the bar.
    EXPECT_DOUBLE_EQ(layout.colour_range->lo, -layout.colour_range->hi);
  }
}

TEST(FieldMap, MismatchedValuesAreAnInputError) {
  const Polygons2D mesh = testing::triangle_mesh(kLx, kLy, 4, 2);
  const std::vector<double> f(3, 1.0);
  EXPECT_THROW(render_map(testing::output_dir() / "bad.png", field_figure(mesh, f), {}),
               InputError);
  Polygons2D broken = mesh;
  broken.vertices.back() = 999;
  EXPECT_THROW(broken.validate(), InputError);
}

}  // namespace
}  // namespace frazil::render
