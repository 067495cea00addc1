#pragma once
// Test helpers for figure tests: read a PNG back with cairo and look at its pixels, and build
// small synthetic meshes (triangulated rectangles) as plain polygons.

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "render/color.hpp"
#include "render/field_map.hpp"

namespace frazil::render::testing {

class PngProbe {
 public:
  explicit PngProbe(const std::filesystem::path& path)
      : surface_(cairo_image_surface_create_from_png(path.c_str())) {
    if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("cannot read PNG " + path.string());
    }
    cairo_surface_flush(surface_);
    data_ = cairo_image_surface_get_data(surface_);
    stride_ = cairo_image_surface_get_stride(surface_);
  }
  ~PngProbe() { cairo_surface_destroy(surface_); }
  PngProbe(const PngProbe&) = delete;
  PngProbe& operator=(const PngProbe&) = delete;

  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }
  // 0xAARRGGBB of pixel (x, y) (premultiplied; our figures are opaque).
  std::uint32_t argb(int x, int y) const {
    return *reinterpret_cast<const std::uint32_t*>(data_ + y * stride_ + 4 * x);
  }
  Rgb rgb(int x, int y) const {
    const std::uint32_t p = argb(x, y);
    return {((p >> 16) & 0xff) / 255.0, ((p >> 8) & 0xff) / 255.0, (p & 0xff) / 255.0};
  }
  Rgb rgb(double x, double y) const { return rgb(static_cast<int>(x), static_cast<int>(y)); }
  // Number of distinct colours in the image.
  std::size_t distinct_colours() const {
    std::set<std::uint32_t> s;
    for (int y = 0; y < height(); ++y)
      for (int x = 0; x < width(); ++x) s.insert(argb(x, y));
    return s.size();
  }

 private:
  cairo_surface_t* surface_;
  unsigned char* data_ = nullptr;
  int stride_ = 0;
};

// Coverage in [0, 1] of pixel (x, y) by a line of `colour` drawn over white; 0 if the pixel's
// colour is not a blend of the two (coverage from the red channel, checked against the blue).
inline double line_coverage(const PngProbe& png, int x, int y, const Rgb& colour) {
  const Rgb c = png.rgb(x, y);
  const double w = std::clamp((1.0 - c.r) / (1.0 - colour.r), 0.0, 1.0);
  const double hue_ok = std::abs((1.0 - c.b) / (1.0 - colour.b + 1e-9) - w);
  return w > 0.05 && hue_ok < 0.25 ? w : 0.0;
}

// The line's centre row in a pixel column: coverage-weighted mean of pixels near the colour;
// -1 if no pixel of rows y0..y1 is.
inline double line_row(const PngProbe& png, int x, const Rgb& colour, int y0, int y1) {
  double sum = 0.0, weight = 0.0;
  for (int y = y0; y <= y1; ++y) {
    const double w = line_coverage(png, x, y, colour);
    sum += w * (y + 0.5);
    weight += w;
  }
  return weight > 0.0 ? sum / weight : -1.0;
}

inline double colour_distance(const Rgb& a, const Rgb& b) {
  return std::sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) +
                   (a.b - b.b) * (a.b - b.b));
}

// The rectangle [0, lx] x [0, ly] as nx * ny quads, each split into two triangles (indexed form).
inline Polygons2D triangle_mesh(double lx, double ly, int nx, int ny) {
  Polygons2D m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.points.push_back({lx * i / nx, ly * j / ny});
  const auto id = [&](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      for (Index v : {id(i, j), id(i + 1, j), id(i + 1, j + 1)}) m.vertices.push_back(v);
      m.offsets.push_back(static_cast<Index>(m.vertices.size()));
      for (Index v : {id(i, j), id(i + 1, j + 1), id(i, j + 1)}) m.vertices.push_back(v);
      m.offsets.push_back(static_cast<Index>(m.vertices.size()));
    }
  }
  return m;
}

// Cell centroids of a polygon mesh (vertex average, exact for triangles).
inline std::vector<std::array<double, 2>> centroids(const Polygons2D& m) {
  std::vector<std::array<double, 2>> c;
  for (Index k = 0; k < m.n_cells(); ++k) {
    std::array<double, 2> s{0.0, 0.0};
    const Index a = m.offsets[static_cast<std::size_t>(k)];
    const Index b = m.offsets[static_cast<std::size_t>(k) + 1];
    for (Index v = a; v < b; ++v) {
      const auto& p = m.points[static_cast<std::size_t>(
          m.vertices.empty() ? v : m.vertices[static_cast<std::size_t>(v)])];
      s[0] += p[0] / (b - a);
      s[1] += p[1] / (b - a);
    }
    c.push_back(s);
  }
  return c;
}

inline std::filesystem::path output_dir() {
  const auto dir = std::filesystem::temp_directory_path() / "frazil_render_tests";
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace frazil::render::testing
